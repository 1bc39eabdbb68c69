# Issue 17, stage 20: stage 19's start, model, cost and variants with the stance sweep's clock
# restarted at an early stance (stage20/walking_space.yaml) and the slow walk's RG drive started
# at the walk's (stage20/slow.yaml). Stage 19's start lost its slow walk in every variant: an
# early-landed hind leg pushed at fully retracted stance set points, which then jumped forward at
# the RG's zero crossing (docs/model.md, stance_sweep_early_stance).
#   felis optimize configs/optimize/walk_stage20.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage20
algorithm: cmaes
objective: gait
population: 16
generations: 12
seed: 20
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage20/walk.yaml
  - stage20/slow.yaml
  - stage20/trot.yaml
parameters: stage20/walking_space.yaml
start_from: start/stage19.yaml
variants:
  - {start.drop_height: 0.005}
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
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 1000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 600}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 3000}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], band: [0.5, 0.65], weight: 1000}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
