# Issue 17, stage 8: stage 5's cost, search space and free CPG inputs, from stage 5's answer, with
# the structural additions of stages 6-7 free but starting where they change nothing: the stance
# sweep at 0, the unload timeout at 1 s (longer than any burst) and the forelimbs' own-load share
# of F^A at 0 (configs/params/walking_space.yaml). Stage 5's step (sigma0 0.03), a larger
# population (24): stages 6 and 7, which started away from stage 5's set, never got back below
# cost 240.
#   felis optimize configs/optimize/walk_stage8.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage8
algorithm: cmaes
objective: gait
population: 24
generations: 40
seed: 8
cmaes:
  sigma0: 0.03
duration: 12.0
scenarios:
  - ../../results/optimization/walk_stage5/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/trot.yaml
parameters: ../params/walking_space.yaml
start_from: ../../results/optimization/walk_stage5/best.yaml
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
