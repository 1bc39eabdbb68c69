# Stage 56's search space and start (configs/optimize/walk_stage56.yaml): trot_liftoffs2's answer
# with the swing's velocity reflex at 0.4 (G_swing_V, 0.128) and the pitch-rate reflex at 0.6 s/rad
# (G_tilt_pitch_rate, 0.07, fixed until now), the pitch reflex free too. Why, measured on that
# answer (20 s from 5 mm, 2026-12-22): the walks' short lift-offs are a hind paw that lands at
# 2 m/s and rebounds (22 N, then under 0.8 N within 60 ms) and a forepaw that unloads late in
# stance while the torso pitches +-0.12-0.17 rad. Damping the swing and the pitch gives walk 5 3 22
# 20 a foot (20 21 43 37) at 0.314 m/s, slow 33 9 18 5 (32 22 30 45) at 0.199, trot 0 0 0 0 at
# 0.441 (0.467), its footfalls 0.128 off (0.044).
base: ../../../results/optimization/trot_liftoffs2/best.yaml
parameters:
  G_swing_V: {value: 0.4, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.6, range: [0, 2]}
  G_tilt_pitch: {value: 3.181828936226457, range: [0, 10]}
