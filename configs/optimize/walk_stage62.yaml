# Issue 17, stage 62: stage 61 continued from its answer on the same episodes (5 mm; 12 mm on
# friction 0.6), the walks' stride at 40000 (20000). Stage 61's answer meets the speed rows (walk
# 0.307, slow 0.204, trot 0.527 m/s from 5 mm) with fewer short lift-offs than the shipped set,
# but its slow walk's stride is 0.190 m (0.2 asked). sigma0 0.015, seed 62, 20 generations.
#   felis optimize configs/optimize/walk_stage62.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage62
algorithm: cmaes
objective: gait
population: 16
generations: 20
seed: 62
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage62/walk.yaml
  - stage62/slow.yaml
  - stage62/trot.yaml
parameters: ../../results/optimization/walk_stage61/best.yaml
start_from: ../../results/optimization/walk_stage61/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012, terrain.friction: 0.6}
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
  - {measure: survival, weight: 30000}
  - {measure: phase_error, tolerance: 0.06, weight: 6000}
  - {measure: phase_error, scenarios: [trot], tolerance: 0.04, weight: 40000}
  - {measure: steady_speed, scenarios: [walk], band: [0.31, 0.8], weight: 100000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.52, weight: 15000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.3, weight: 40000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 15000}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 6000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 40000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.56], weight: 20000}
  - {measure: foot_clearance, at_least: 0.02, weight: 150000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 150}
  - {measure: swing_duration, scenarios: [trot], at_least: 0.15, weight: 5000}
