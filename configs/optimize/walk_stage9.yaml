# Issue 17, stage 9: stage 5's cost and search space (configs/params/walking_space.yaml, stage 8's
# additions at their neutral start), from stage 5's answer with the hindlimb PF windows exchanged
# (configs/optimize/start/stage9.yaml) and the walk's and slow walk's RG periods at 1.2 and 1.4 s
# (configs/optimize/stage9/). One at a time on stage 5's set the exchange gave a slow walk of
# 0.220 m/s with 0.24 m strides and fore swings of 0.19 s, and with the slow walk's CPG input the
# speed rose with the period (0.9 s: 0.133, 1.0: 0.178, 1.1: 0.220, 1.2: 0.229, 1.4: 0.189 m/s),
# while the trot's footfalls drifted (phase error 0.22). The walk's period range is widened to
# [0.8, 1.4] for it.
#   felis optimize configs/optimize/walk_stage9.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage9
algorithm: cmaes
objective: gait
population: 16
generations: 30
seed: 9
cmaes:
  sigma0: 0.03
duration: 12.0
scenarios:
  - stage9/walk.yaml
  - stage9/slow.yaml
  - stage9/trot.yaml
parameters: ../params/walking_space.yaml
start_from: start/stage9.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
variant_aggregate: mean
free:
  walk.controller.cpg.period: [0.8, 1.4]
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
