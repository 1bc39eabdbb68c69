# Issue 17, stage 12: every stretch term of the reflex laws rectified (stretch_rectification:
# positive_part, configs/optimize/stage12/walking_space.yaml), from stage 11's answer
# (results/optimization/walk_stage11/) with stage 10's cost, the phase term at 2000. In stages
# 5-11 the stance hip brakes in every gait: eq 8's load x (l_BFA - l_stand) term is negative
# because the hip works 0.35-0.48 rad more extended than standing, so BFA is off (0.02-0.06) while
# IP's postural reflex saturates (0.93-1.00); the net stance hip torque is a flexor's,
# -0.55..-0.72 N m. Rectified, eq 8 can only excite BFA and eq 9 only inhibit IP.
#   felis optimize configs/optimize/walk_stage12.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage12
algorithm: cmaes
objective: gait
population: 16
generations: 50
seed: 12
cmaes:
  sigma0: 0.03
duration: 12.0
scenarios:
  - ../../results/optimization/walk_stage11/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage11/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage11/best_scenarios/trot.yaml
parameters: stage12/walking_space.yaml
start_from: ../../results/optimization/walk_stage11/best.yaml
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
  - {measure: phase_error, tolerance: 0.06, weight: 2000}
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
