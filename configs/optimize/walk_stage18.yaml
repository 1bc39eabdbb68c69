# Issue 17, stage 18: stage 17's cost and variants from stage 15's answer (the shipped set) with
# VA's own-foot-load feedback free (G_VA_Fleg, from 0.2) and VA's swing set point widened
# (stage18/walking_space.yaml; start/stage18.yaml), so that a supporting hind leg keeps its knee
# extended while the other hind leg swings. Stage 17 (a weaker stance hip brake) found only slower
# sets: walk 0.167, slow 0.136, trot 0.208 m/s.
#   felis optimize configs/optimize/walk_stage18.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage18
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 18
cmaes:
  sigma0: 0.02
duration: 20.0
scenarios:
  - ../../results/optimization/walk_stage15/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage15/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage15/best_scenarios/trot.yaml
parameters: stage18/walking_space.yaml
start_from: start/stage18.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
  - {terrain.friction: 0.6}
  - {model.torso.mass: 3.63}
variant_aggregate: mean
free:
  walk.controller.cpg.period: [0.6, 1.3]
  slow.controller.cpg.period: [0.9, 1.8]
  trot.controller.cpg.period: [0.35, 0.65]
  walk.controller.cpg.stance_fraction: [0.45, 0.65]
  slow.controller.cpg.stance_fraction: [0.5, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
  walk.controller.cpg.drive: [0.7, 1.6]
  slow.controller.cpg.drive: [0.7, 1.6]
  trot.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 3000}
  - {measure: phase_error, tolerance: 0.06, weight: 2000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 1000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 600}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 3000}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], band: [0.5, 0.65], weight: 1000}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
