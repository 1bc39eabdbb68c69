# Issue 17, stage 41: stage 40's answer and cost, with seven values freed and one range widened that
# time and size the hind swing's start (configs/optimize/stage41/space.yaml: the PF neurons' share
# of the RG burst before the swing law, the unload gate, BFP's swing gain and set point, the stance
# VA's own-load and RG drives), each starting where it changes nothing. Stage 40 (stopped at 15
# generations) brought the slow walk's cycle back to 0.99 s, but its walk slowed to 0.298 m/s and
# the slow walk to 0.86 x the walk: the walk's speed band starts at 0.32 m/s here and the
# walk-over-slow order costs 10000 (3000). 40 generations.
#   felis optimize configs/optimize/walk_stage41.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage41
algorithm: cmaes
objective: gait
population: 16
generations: 40
seed: 41
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage41/walk.yaml
  - stage41/slow.yaml
  - stage41/trot.yaml
parameters: stage41/space.yaml
start_from: stage41/space.yaml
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
  - {measure: steady_speed, scenarios: [walk], band: [0.32, 0.8], weight: 10000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 15000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 10000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 15000}
  - {measure: cycle, scenarios: [slow], at_least: 1.0, weight: 10000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.21, weight: 20000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 20000}
  - {measure: foot_clearance, scenarios: [trot], at_least: 0.015, weight: 50000, label: trot_clearance}
  - {measure: foot_clearance, at_least: 0.015, weight: 4000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 5}
