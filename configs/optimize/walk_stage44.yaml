# Issue 17, stage 44: stage 43's search (stage 42's episodes and cost with a swing_duration term on
# the trot) from a new start: the shipped set with VA's reach set point at -0.15 (0.27), where the
# slow walk's forefeet clear 24 mm and the trot runs 0.50 m/s with hind duty 0.63 but its
# footfall pattern 0.32 cycle off, and the RG flexor drive of BFP (G_RG_BFP) free
# (configs/optimize/stage44/space.yaml). 40 generations, sigma0 0.02 (0.015).
#   felis optimize configs/optimize/walk_stage44.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage44
algorithm: cmaes
objective: gait
population: 16
generations: 40
seed: 44
cmaes:
  sigma0: 0.02
duration: 20.0
scenarios:
  - stage44/walk.yaml
  - stage44/slow.yaml
  - stage44/trot.yaml
parameters: stage44/space.yaml
start_from: stage44/space.yaml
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
  - {measure: swing_duration, scenarios: [trot], at_least: 0.15, weight: 5000}
