# Issue 17, stage 57: stage 56 continued from its answer on stage 49's four episodes (stage 56
# had two) and stage 56's cost with the walks' stride at 20000 (3000). Stage 56's answer trots at
# 0.496 m/s with 0-1 short lift-offs a foot from all five starts and walks at 0.299 m/s with 1-21,
# but its slow walk makes 0.161 m strides at 0.176 m/s. sigma0 0.015, 20 generations.
#   felis optimize configs/optimize/walk_stage57.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage57
algorithm: cmaes
objective: gait
population: 16
generations: 20
seed: 57
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage57/walk.yaml
  - stage57/slow.yaml
  - stage57/trot.yaml
parameters: ../../results/optimization/walk_stage56/best.yaml
start_from: ../../results/optimization/walk_stage56/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012, terrain.friction: 0.6}
  - {model.torso.mass: 3.63, terrain.friction: 1.2}
  - {model.torso.mass: 2.97, start.drop_height: 0.010}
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
  - {measure: phase_error, scenarios: [trot], tolerance: 0.04, weight: 40000}
  - {measure: steady_speed, scenarios: [walk], band: [0.31, 0.8], weight: 30000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.52, weight: 15000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.3, weight: 40000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 15000}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 6000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 20000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.56], weight: 20000}
  - {measure: foot_clearance, at_least: 0.02, weight: 150000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 150}
  - {measure: swing_duration, scenarios: [trot], at_least: 0.15, weight: 5000}
