# Issue 17, stage 1: the three gaits at cat speeds on one parameter set, by CMA-ES on the issue's
# done-when as gait terms. Search space: configs/params/walking_space.yaml (wide ranges, the
# stance stretch from the standing fibre length, the CPG swing gated on unloading); the CPG input
# of each gait (period, stance fraction) is free.
#   felis optimize configs/optimize/walk_stage1.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage1
algorithm: cmaes
objective: gait
population: 16
generations: 52
seed: 1
cmaes:
  sigma0: 0.05
duration: 8.0        # s per episode; the measures start at each scenario's measure_from (2 s)
scenarios: [start/walk.yaml, start/slow.yaml, start/trot.yaml]   # frozen: issue #6's gait files
parameters: ../params/walking_space.yaml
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
  - {measure: survival, weight: 300}
  - {measure: phase_error, tolerance: 0.08, weight: 100}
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
