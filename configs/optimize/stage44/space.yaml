# Stage 44's search space and start (configs/optimize/walk_stage44.yaml): the shipped set (stage
# 42's answer) with VA's reach set point started at -0.15 (0.27) and the new RG flexor drive of
# BFP (G_RG_BFP) free from 0. On stage 42's set lambda_reach_VA -0.15 alone (20 s, 2026-12-21):
# the slow walk's forefeet clear 24 mm (10), its cycle 1.00 s, 0.246 m/s; the walk 0.306 m/s; the
# trot 0.497 m/s with hind duty 0.63 (0.75) and hind feet 33-38 mm up, but its hind feet land
# 0.13 s before their diagonal forefeet (phase error 0.32): the search has to find that trot's
# footfalls.
base: ../../../results/optimization/walk_stage42/best.yaml
parameters:
  lambda_reach_VA: {value: -0.15}
  G_RG_BFP: {value: 0, range: [0, 2]}
