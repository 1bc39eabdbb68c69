# Issue 17, an exploration (not a stage): is there a trot without short lift-offs anywhere near the
# shipped set? The trot alone (stage 49's trot file) from stage 49's answer with the heave reflex
# free (stage53/space.yaml), a wide step (sigma0 0.05), two start conditions, and the short lift-offs
# of the worst foot at 300 a lift-off against speed (at least 0.45 m/s), pattern and duty. Only the
# trot: a set found here has still to walk.
#   felis optimize configs/optimize/trot_liftoffs.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: trot_liftoffs
algorithm: cmaes
objective: gait
population: 16
generations: 30
seed: 54
cmaes:
  sigma0: 0.05
duration: 20.0
scenarios:
  - stage53/trot.yaml
parameters: stage53/space.yaml
start_from: stage53/space.yaml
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
  - {measure: steady_speed, at_least: 0.45, weight: 15000}
  - {measure: duty_factor, band: [0.3, 0.6], weight: 20000}
  - {measure: foot_clearance, at_least: 0.02, weight: 150000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 300}
