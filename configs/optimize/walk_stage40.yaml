# Issue 17, stage 40: stage 39's answer (the trot's hind feet clear 18-21 mm) searched on with the
# slow walk held to its criteria. Stage 39 let the slow walk's cycle fall to 0.83 s (its CPG
# period 0.98 s: extra forefoot steps) and its strides to 0.18-0.21 m, because the slow cycle cost
# 2000 per s and the stride 3000 per m. Here the slow cycle must reach 1.0 s (10000 per s) and
# every walk's stride 0.21 m (20000 per m); the rest is stage 39's cost. 36 generations.
#   felis optimize configs/optimize/walk_stage40.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage40
algorithm: cmaes
objective: gait
population: 16
generations: 36
seed: 40
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage40/walk.yaml
  - stage40/slow.yaml
  - stage40/trot.yaml
parameters: ../../results/optimization/walk_stage39/best.yaml
start_from: ../../results/optimization/walk_stage39/best.yaml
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
