# Issue 17, an exploration (not a stage): can the walks regain their speed and strides with the
# heave reflex held where the trot needs it? The walk and the slow walk alone (stage 56's files and
# CPG inputs free) from stage 56's answer with G_heave_rate fixed at 3.04 s/m
# (walks_heave/params.yaml), the trot explorations' wide step (sigma0 0.05), two start conditions,
# stage 56's walk terms. Only the walks: a set found here has still to trot.
#   felis optimize configs/optimize/walks_heave.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walks_heave
algorithm: cmaes
objective: gait
population: 16
generations: 20
seed: 59
cmaes:
  sigma0: 0.05
duration: 20.0
scenarios:
  - walks_heave/walk.yaml
  - walks_heave/slow.yaml
parameters: walks_heave/params.yaml
start_from: walks_heave/params.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012, terrain.friction: 0.6}
variant_aggregate: mean
free:
  walk.controller.cpg.period: [0.6, 1.3]
  slow.controller.cpg.period: [0.9, 1.8]
  walk.controller.cpg.stance_fraction: [0.45, 0.65]
  slow.controller.cpg.stance_fraction: [0.5, 0.65]
  walk.controller.cpg.drive: [0.7, 1.6]
  slow.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 30000}
  - {measure: phase_error, tolerance: 0.06, weight: 6000}
  - {measure: steady_speed, scenarios: [walk], band: [0.31, 0.8], weight: 30000}
  - {measure: steady_speed, scenarios: [slow], at_least: 0.15, weight: 600}
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.3, weight: 40000}
  - {measure: cycle, scenarios: [slow], at_least: 1.1, weight: 6000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: stride_length, at_least: 0.2, weight: 3000}
  - {measure: duty_factor, band: [0.55, 0.8], weight: 50}
  - {measure: foot_clearance, at_least: 0.02, weight: 150000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 150}
