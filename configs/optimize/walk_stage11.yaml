# Issue 17, stage 11: stage 10's cost with the footfall-phase term three times as heavy (3000 per
# cycle beyond 0.06), from stage 10's answer (results/optimization/walk_stage10/best.yaml and its
# best_scenarios/), with half its step (sigma0 0.02). Stage 10 doubled the walk's speed and
# strides of stage 5 (20 s: walk 0.208 m/s, stride 0.232 m; slow 0.149, 0.204 m) but its trot's
# forefeet land 0.19 cycle early against the hind feet (phase error 0.19): the hind swing waits
# for its foot to unload and lifts 0.1 s after the swing law starts.
#   felis optimize configs/optimize/walk_stage11.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage11
algorithm: cmaes
objective: gait
population: 16
generations: 50
seed: 11
cmaes:
  sigma0: 0.02
duration: 12.0
scenarios:
  - ../../results/optimization/walk_stage10/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage10/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage10/best_scenarios/trot.yaml
parameters: ../params/walking_space.yaml
start_from: ../../results/optimization/walk_stage10/best.yaml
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
  - {measure: phase_error, tolerance: 0.06, weight: 3000}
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
