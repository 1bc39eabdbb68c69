# Issue 17, stage 34: stage 30's cost over 40 s episodes (as stage 32) with the contact solver at
# 20 iterations, the footfall phases, survival and clearance weighted up, from stage 30's answer
# and CPG inputs, over the same 49 parameters and 9 CPG inputs.
# Why: at 10 solver iterations the contacts are not converged (docs/performance.md, "Solver
# iterations"): with 20, 40 or 80 the shipped trot's hind feet lift 4-6 mm instead of 9-10, and the
# searches so far tuned the gaits to that error. Stage 32 (40 s episodes) survived 17 of the 18 runs
# of 60 s but its trot's footfalls are 0.136 cycle off; at 20 iterations its slow walk falls from 2
# of the 5 starts, stage 30's from 1.
#   felis optimize configs/optimize/walk_stage34.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage34
algorithm: cmaes
objective: gait
population: 16
generations: 8
seed: 34
cmaes:
  sigma0: 0.012
duration: 40.0
scenarios:
  - stage34/walk.yaml
  - stage34/slow.yaml
  - stage34/trot.yaml
parameters: stage25/walking_space.yaml
start_from: ../../results/optimization/walk_stage30/best.yaml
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
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 10000}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 3000}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 10000}
  - {measure: cycle, scenarios: [slow], at_least: 1.2, weight: 100}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 500}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 1000}
  - {measure: foot_clearance, at_least: 0.015, weight: 4000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
