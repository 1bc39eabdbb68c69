# Issue 17, stage 2: stage 1's answer refined with the footfall pattern weighted up (the trot's
# phases were 0.2 cycle off) and 12 s episodes. Starts from stage 1's best.yaml and its
# best_scenarios (their CPG inputs), so run stage 1 first:
#   felis optimize configs/optimize/walk_stage1.yaml --set generations=52
#   felis optimize configs/optimize/walk_stage2.yaml [--threads N] [--resume]
# Its best.yaml is configs/params/optimized.yaml. Keys and defaults: docs/optimize.md.
name: walk_stage2
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 2
cmaes:
  sigma0: 0.02
duration: 12.0
scenarios:
  - ../../results/optimization/walk_stage1/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage1/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage1/best_scenarios/trot.yaml
parameters: ../params/walking_space.yaml
start_from: ../../results/optimization/walk_stage1/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
variant_aggregate: mean
free:
  walk.controller.cpg.period: [0.6, 1.1]
  slow.controller.cpg.period: [0.95, 1.8]
  trot.controller.cpg.period: [0.35, 0.7]
  walk.controller.cpg.stance_fraction: [0.35, 0.65]
  slow.controller.cpg.stance_fraction: [0.35, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
terms:
  - {measure: survival, weight: 1000}
  - {measure: phase_error, tolerance: 0.06, weight: 1000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 200}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 200}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 200}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 200}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 200}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 20}
  - {measure: cycle, scenarios: [walk], band: [0.6, 1.0], weight: 20}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 20}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 100}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 20}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 20}
  - {measure: foot_clearance, at_least: 0.015, weight: 200}
  - {measure: forward_fraction, weight: 20}
