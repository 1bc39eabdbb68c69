# Issue 17, stage 27: all three gaits on one parameter set again, from stage 26's answer (the trot
# alone at 0.45 m/s or more, its hind feet clearing 15 mm) with stage 25's walk and slow-walk CPG
# inputs and stage 26's trot input. Stage 25's cost, with the trot's speed floor (0.5 m/s) at
# weight 5000 (was 600) so the search keeps the trot that stage 26 found. Why: on stage 26's
# parameters the walk goes 0.37 m/s with phases 0.03 off but falls at 7.6 s, the slow walk at
# 8.9 s; the walks must come back without losing the trot.
#   felis optimize configs/optimize/walk_stage27.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage27
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 27
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage27/walk.yaml
  - stage27/slow.yaml
  - stage27/trot.yaml
parameters: stage25/walking_space.yaml
start_from: ../../results/optimization/walk_stage26/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.00503}
  - {start.drop_height: 0.00506}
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
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 10000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 5000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 3000}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
