# Issue 17, an exploration (not a stage), trot_liftoffs continued: its answer trots with 0-3 short
# lift-offs a foot at 0.405 m/s, its duty 0.66-0.69. The same terms with the speed from 0.52 m/s
# and the duty band to 0.57, sigma0 0.03, 30 generations.
#   felis optimize configs/optimize/trot_liftoffs2.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: trot_liftoffs2
algorithm: cmaes
objective: gait
population: 16
generations: 30
seed: 55
cmaes:
  sigma0: 0.03
duration: 20.0
scenarios:
  - trot_liftoffs2/trot.yaml
parameters: ../../results/optimization/trot_liftoffs/best.yaml
start_from: ../../results/optimization/trot_liftoffs/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012, terrain.friction: 0.6}
variant_aggregate: mean
free:
  trot.controller.cpg.period: [0.35, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
  trot.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 30000}
  - {measure: phase_error, tolerance: 0.06, weight: 20000}
  - {measure: steady_speed, at_least: 0.52, weight: 15000}
  - {measure: duty_factor, band: [0.3, 0.57], weight: 20000}
  - {measure: foot_clearance, at_least: 0.02, weight: 150000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 300}
