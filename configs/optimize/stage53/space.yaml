# Stage 53's search space and start (configs/optimize/walk_stage53.yaml): the shipped set (stage
# 49's answer) with the new heave reflex on (G_heave_rate 1.5 s/m) and free. On stage 52's trot
# (20 s, 2026-12-22) 10 s/m cuts the bounce to 0.9 cm and the short lift-offs to 13-68 a foot
# (84-95), at 0.41 m/s; on stage 49's set 2 and 5 make the trot fall (at 16.1 s and 4.9 s), and at
# 1.5 the trot runs 0.48 m/s with 75-83 and the walk 0.29 m/s: the search has to carry the gaits
# to larger gains.
base: ../../../results/optimization/walk_stage49/best.yaml
parameters:
  G_heave_rate: {value: 1.5, range: [0, 10]}
