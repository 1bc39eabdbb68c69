# Issue 17, stage 42: stage 38's search (its episodes, 3 variants x 20 s, and its cost) again, from
# its own answer (the shipped set) with seven more values free and one range widened
# (configs/optimize/stage42/space.yaml: the PF neurons' share of the RG burst before the swing law,
# the unload gate, BFP's swing gain and set point, the stance VA's own-load and RG drives), each
# starting where it changes nothing. A continuation of stage 38 with its own values found nothing
# better in 20 generations; these are new directions. 40 generations.
#   felis optimize configs/optimize/walk_stage42.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage42
algorithm: cmaes
objective: gait
population: 16
generations: 40
seed: 42
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage42/walk.yaml
  - stage42/slow.yaml
  - stage42/trot.yaml
parameters: stage42/space.yaml
start_from: stage42/space.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012, terrain.friction: 0.6}
  - {model.torso.mass: 3.63, terrain.friction: 1.2}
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
  - {measure: phase_error, scenarios: [trot], tolerance: 0.08, weight: 20000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 10000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 15000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 15000}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 2000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 3000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 1000}
  - {measure: foot_clearance, at_least: 0.015, weight: 4000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 5}
