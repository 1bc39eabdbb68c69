# Stage 18's start (configs/optimize/walk_stage18.yaml): stage 15's answer
# (results/optimization/walk_stage15/best.yaml, the shipped set) with VA's own-foot-load feedback
# at 0.2 (G_VA_Fleg; 0 in stage 15) and the ranges of stage 18's space.
base: ../../../results/optimization/walk_stage15/best.yaml
parameters:
  G_VA_Fleg: {value: 0.2, range: [0, 2]}
  lambda_VA: {value: 0.1311639745985127, range: [0, 0.25]}
  G_tilt_roll: {value: 21.992471783291744, range: [0, 80]}
  G_tilt_roll_rate: {value: 1.9586920422030563, range: [0, 8]}
  swing_min_airborne: {value: 0.0, range: [0, 0.16]}
