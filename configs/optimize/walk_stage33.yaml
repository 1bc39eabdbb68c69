# Issue 17, stage 33: stage 32's muscle and reflex set held fixed; only the trot's CPG input moves.
# Why: stage 32 survived 17 of the 18 runs of 60 s, but its trot's footfalls are 0.136 cycle off
# the pattern (issue 17 asks 0.12) and it trots at 0.457 m/s (asks 0.5). The CPG input is the
# paper's only per-gait setting, so the walk and the slow walk are untouched.
#   felis optimize configs/optimize/walk_stage33.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage33
algorithm: cmaes
objective: gait
population: 10
generations: 10
seed: 33
cmaes:
  sigma0: 0.1
duration: 40.0
scenarios:
  - stage33/trot.yaml
parameters: stage33/fixed_params.yaml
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
  trot.controller.cpg.period: [0.35, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
  trot.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 10000}
  - {measure: phase_error, tolerance: 0.06, weight: 6000}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 10000}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 1000}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
