# Issue 17, stage 26: the trot alone, from stage 25's answer (the landing; docs/model.md
# "Landing"), for issue 17's trot: at least 0.5 m/s. Why: in every three-gait search (stages
# 13-25) the trot stayed at 0.24-0.31 m/s, at or below the walk, while the cost's walk terms
# dominated; issue 17 suggests a staged search (trot, then walk, then all three). The parameter
# space is stage 25's; the trot's period, stance fraction and drive are free. A wider sigma0
# (0.03, twice stage 25's) because one gait's search may move further. The next stage must bring
# the walks back on the same parameters.
#   felis optimize configs/optimize/walk_stage26.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: walk_stage26
algorithm: cmaes
objective: gait
population: 16
generations: 45
seed: 26
cmaes:
  sigma0: 0.03
duration: 20.0
scenarios:
  - stage26/trot.yaml
parameters: stage25/walking_space.yaml
start_from: ../../results/optimization/walk_stage25/best.yaml
variants:
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.00503}
  - {start.drop_height: 0.00506}
  - {start.drop_height: 0.012}
  - {terrain.friction: 0.6}
  - {model.torso.mass: 3.63}
variant_aggregate: mean
free:
  trot.controller.cpg.period: [0.35, 0.65]
  trot.controller.cpg.stance_fraction: [0.4, 0.6]
  trot.controller.cpg.drive: [0.7, 1.6]
terms:
  - {measure: survival, weight: 3000}
  - {measure: phase_error, tolerance: 0.06, weight: 2000}
  - {measure: steady_speed, scenarios: [trot], at_least: 0.5, weight: 10000}
  - {measure: cycle, scenarios: [trot], at_most: 0.6, weight: 100}
  - {measure: duty_factor, scenarios: [trot], band: [0.3, 0.6], weight: 100}
  - {measure: foot_clearance, at_least: 0.015, weight: 400}
  - {measure: forward_fraction, weight: 20}
  - {measure: short_liftoffs, weight: 0.2}
