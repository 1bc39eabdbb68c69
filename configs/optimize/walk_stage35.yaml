# Issue 17, stage 35: stage 34's cost and episodes (40 s, 20 solver iterations, the 8 variants)
# from stage 34's answer with the hind VA's swing postural reflex silent in the flexor phase
# (options.va_swing_reflex: silent) and swing_reach_onset 0.7: on stage 34's set this lifts every
# trot foot 16-22 mm (3-4 mm hind before) and the walk's hind feet 34-42 mm, with no falls in 10
# starts, but the trot runs 0.41 m/s with its phases 0.19-0.42 cycle off (docs/model.md, "The hind
# VA's swing reflex"). The trot's speed terms are weighted up (it is the one speed criterion not
# met); sigma0 0.015 (stage 34: 0.012) because the start is further from the optimum; 50 parameters
# (stage 34's 49 and G_VA_Y) and the 9 CPG inputs.
#   felis optimize configs/optimize/walk_stage35.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage35
algorithm: cmaes
objective: gait
population: 16
generations: 8
seed: 35
cmaes:
  sigma0: 0.015
duration: 40.0
scenarios:
  - stage35/walk.yaml
  - stage35/slow.yaml
  - stage35/trot.yaml
parameters: stage35/space.yaml
start_from: stage35/space.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.00503}
  - {start.drop_height: 0.00506}
  - {start.drop_height: 0.012}
  - {terrain.friction: 0.6}
  - {model.torso.mass: 3.63}
  - {terrain.friction: 1.2}
  - {model.torso.mass: 2.97}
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
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 1000}
  - {measure: foot_clearance, at_least: 0.015, weight: 4000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
