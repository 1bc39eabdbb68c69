# Issue 17, stage 10: speed first. Stage 9's start with the swing-onset unload timeout at 0.05 s
# (configs/optimize/start/stage10.yaml) and the walk at a 1.1 s RG period (configs/optimize/stage10/).
# Stages 5-9 weighted a short lift-off as 1 and 0.1 m/s of missing speed as 20: in stage 5's best
# the 72 short lift-offs made 72 of its cost of 202.6, more than the three speeds' shortfall (81)
# less the strides. Here the speeds and strides weigh 3-5 times as much and a short lift-off 0.2;
# the timeout starts at 0.05 s, where the walk steps at 0.7-1.1 s periods (stage 8 started it at
# 1 s with a step of 0.03 s and never reached it). Survival and the footfall phases keep their
# weights. The cycle terms order the patterns: slow >= 1.2 s, walk 0.7-1.1 s, trot <= 0.6 s.
#   felis optimize configs/optimize/walk_stage10.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage10
algorithm: cmaes
objective: gait
population: 16
generations: 50
seed: 10
cmaes:
  sigma0: 0.04
duration: 12.0
scenarios:
  - stage10/walk.yaml
  - stage10/slow.yaml
  - stage10/trot.yaml
parameters: ../params/walking_space.yaml
start_from: start/stage10.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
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
  - {measure: survival, weight: 1000}
  - {measure: phase_error, tolerance: 0.06, weight: 1000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 1000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 600}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 800}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 600}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
