# Issue 17, stage 36: from stage 35's answer and CPG inputs (va_swing_reflex: silent), over the
# same 50 parameters and 9 CPG inputs, with the terms that stage 35 traded away weighted so that
# they count: its walk lifts every foot 16-62 mm and its trot 11-27 mm, but its slow walk strides
# 0.13-0.17 m and steps every 0.65-0.83 s (shorter than the walk's 0.805), because those terms
# were cheap: a 5 cm stride deficit cost 25 (stride weight 500 per m), a cycle 0.4 s short 40, a
# clearance 10 mm short 40. Here stride 20000 per m, the slow cycle at least 1.0 s at 5000 per s,
# clearance 100000 per m (10 mm short: 1000, as a trot 0.067 m/s too slow).
#   felis optimize configs/optimize/walk_stage36.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage36
algorithm: cmaes
objective: gait
population: 16
generations: 8
seed: 36
cmaes:
  sigma0: 0.012
duration: 40.0
scenarios:
  - stage36/walk.yaml
  - stage36/slow.yaml
  - stage36/trot.yaml
parameters: ../../results/optimization/walk_stage35/best.yaml
start_from: ../../results/optimization/walk_stage35/best.yaml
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
  - {measure: cycle, scenarios: [slow], at_least: 1.0, weight: 5000}
  - {measure: cycle, scenarios: [walk], band: [0.7, 1.1], weight: 100}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: stride_length, scenarios: [walk, slow], at_least: 0.2, weight: 20000}
  - {measure: duty_factor, scenarios: [walk, slow], band: [0.55, 0.8], weight: 50}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 1000}
  - {measure: foot_clearance, at_least: 0.015, weight: 100000}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
