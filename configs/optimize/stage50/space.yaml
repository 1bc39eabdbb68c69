# Stage 50's search space and start (configs/optimize/walk_stage50.yaml): the shipped set (stage
# 49's answer) with the new touch-down rule on for the hind legs (swing_touchdown_airborne_H
# 0.06 s) and free for both pairs. On stage 49's set with _H 0.06 alone (20 s, 2026-12-21) the
# walks' hind feet make 2-10 short lift-offs (19-44), the walk 0.294 and the slow walk 0.244 m/s,
# but the trot loses its pattern (cycle 0.28 s, phase error 0.33): the search has to find that
# trot's footfalls again. With _F 0.06 alone the trot is 0.11 off and 0.45 m/s.
base: ../../../results/optimization/walk_stage49/best.yaml
parameters:
  swing_touchdown_airborne_H: {value: 0.06, range: [0, 0.15]}
  swing_touchdown_airborne_F: {value: 0, range: [0, 0.15]}
