# Issue 17, stage 45: a continuation of stage 44 from its answer (trot 0.54 m/s, hind duty
# 0.55-0.58, but the walk 0.28 m/s, the slow walk 0.84 x the walk, forefeet 10-19 mm, the trot's
# phases 0.15 and its fore duty 0.62-0.66), with the cost reweighted towards what stage 44's
# answer misses: the walk's band from 0.31 m/s at 30000 per m/s (10000 from 0.3), the walk-over-slow
# order at 1.3 and 10000 (1.25, 3000), the trot's duty band to 0.58 at 3000 (0.6, 1000), clearance
# from 18 mm at 40000 per m (15 mm, 4000), the trot's phase tolerance 0.06 (0.08), short lift-offs
# at 2 each (5; the trot's 66-88 a foot cost 440 per variant). 36 generations, sigma0 0.015.
#   felis optimize configs/optimize/walk_stage45.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage45
algorithm: cmaes
objective: gait
population: 16
generations: 36
seed: 45
cmaes:
  sigma0: 0.015
duration: 20.0
scenarios:
  - stage45/walk.yaml
  - stage45/slow.yaml
  - stage45/trot.yaml
parameters: ../../results/optimization/walk_stage44/best.yaml
start_from: ../../results/optimization/walk_stage44/best.yaml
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
  - {measure: phase_error, scenarios: [trot], tolerance: 0.06, weight: 20000}
  - {measure: steady_speed, scenarios: [walk], band: [0.31, 0.8], weight: 30000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 15000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.3, weight: 10000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 15000}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 2000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 3000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.58], weight: 3000}
  - {measure: foot_clearance, at_least: 0.018, weight: 40000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 2}
  - {measure: swing_duration, scenarios: [trot], at_least: 0.15, weight: 5000}
