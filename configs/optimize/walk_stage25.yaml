# Issue 17, stage 25: stage 24 (the doubled elbow flexor, six variants, the walk's speed floor at
# weight 10000) with the landing (docs/model.md "Landing"), from stage 24's answer and CPG inputs.
# Why: every parameter set whose hind legs swung 0.14 s or more fell, because the swing law ended
# with the RG burst while the foot was still in the air and the stance law then extended the
# airborne leg; stage 24's trot swings its hind legs only 0.07-0.08 s with 6-7 mm clearance.
# With a hind landing of 0.07 s (and none in front) stage 24's set survives every start variant
# in every gait; longer landings make the trot faster (0.35-0.55 m/s) but it falls.
#   felis optimize configs/optimize/walk_stage25.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage25
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 25
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage25/walk.yaml
  - stage25/slow.yaml
  - stage25/trot.yaml
parameters: stage25/walking_space.yaml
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
