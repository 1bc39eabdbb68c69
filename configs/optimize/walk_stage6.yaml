# Issue 17, stage 6: stage 5's cost and free CPG inputs, from stage 5's answer, on a narrower
# search space with the stance sweep (configs/params/sweep_space.yaml: 31 values, the rest fixed)
# and a wider step. Stage 5's walk carried its hind feet 3-9 cm behind the hips and swept them
# 5 cm a stride; the sweep moves the hip's and shoulder's stance set points back through the RG
# extensor phase, so that the stance reflex carries the leg back at the CPG's pace.
#   felis optimize configs/optimize/walk_stage6.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage6
algorithm: cmaes
objective: gait
population: 16
generations: 40
seed: 6
cmaes:
  sigma0: 0.1
duration: 12.0
scenarios:
  - ../../results/optimization/walk_stage5/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/trot.yaml
parameters: ../params/sweep_space.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
variant_aggregate: mean
free:
  walk.controller.cpg.period: [0.55, 1.05]
  slow.controller.cpg.period: [1.0, 1.8]
  trot.controller.cpg.period: [0.35, 0.65]
  walk.controller.cpg.stance_fraction: [0.45, 0.65]
  slow.controller.cpg.stance_fraction: [0.5, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
  walk.controller.cpg.drive: [0.7, 1.6]
  slow.controller.cpg.drive: [0.7, 1.6]
  trot.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 1000}
  - {measure: phase_error, tolerance: 0.06, weight: 1000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 200}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 200}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 200}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 400}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 200}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.6, 1.0], weight: 20}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 20}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 100}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 20}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 200}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 1}
