# Issue 17, stage 24: stage 23 (the doubled elbow flexor, six variants, the walk's speed floor at
# weight 10000) from the start it was meant to have. Stages 19-23 started their free drive and
# stance fraction at the middles of their ranges (drive 1.15), because the optimiser read free
# keys' start values without the scenario files' `base:` (fixed in commit b5aae6a); here, as
# intended, they start at stage 15's CPG inputs (walk 0.854 / 0.569, slow 0.997 / 0.564, trot
# 1.054 / 0.517) with the periods of stage22/*.yaml (0.85, 1.128, 0.5 s). From that start, stage
# 15's answer on the EF model falls in none of the six variants in the walk (0.27-0.35 m/s).
#   felis optimize configs/optimize/walk_stage24.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage24
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 24
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage22/walk.yaml
  - stage22/slow.yaml
  - stage22/trot.yaml
parameters: stage21/walking_space.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.00503}
  - {start.drop_height: 0.00506}
  - {start.drop_height: 0.012}
  - {terrain.friction: 0.6}
  - {model.torso.mass: 3.63}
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
  - {measure: survival, weight: 3000}
  - {measure: phase_error, tolerance: 0.06, weight: 2000}
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 10000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 600}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 3000}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
