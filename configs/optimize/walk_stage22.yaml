# Issue 17, stage 22: stage 21's space and cost on configs/models/cat_walking_ef2.yaml (the elbow
# flexor EF at twice its F_max; the model file says why), from stage 15's answer with the walk's
# CPG period at 0.85 s, the slow walk's at 1.128 s (stage 15's walk) and the trot's at 0.5 s,
# scored on six variants: three drop heights 0.03 mm apart (5.00, 5.03, 5.06 mm) in place of the
# single 5 mm run. Why the three: stage 15 at 0.85 s on cat_walking.yaml walks at 0.25-0.27 m/s
# but falls in 3 of 10 runs from drop heights 5.00-5.09 mm (stage 21's README), so one 5 mm run
# is a coin toss on a fast set. On the EF model at those periods stage 15's answer falls in 0 of 6
# of these variants in the walk (0.27-0.35 m/s) and the trot (0.11-0.28), 1 of 6 in the slow walk.
# Population 24 to average the noise.
#   felis optimize configs/optimize/walk_stage22.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage22
algorithm: cmaes
objective: gait
population: 24
generations: 10
seed: 22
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
  - {measure: steady_speed, scenarios: [walk], band: [0.3, 0.8], weight: 1000}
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
