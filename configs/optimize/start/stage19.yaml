# Stage 19's start (configs/optimize/walk_stage19.yaml): stage 15's answer
# (results/optimization/walk_stage15/best.yaml, the shipped set) with a weaker stance hip brake:
# lambda_stance_IP 0.03 (from -0.069) and the hip's stance sweep 0.08 (from 0.024). On the
# 20-degree model: walk 0.270 m/s with 0.305 m strides, trot 0.276, both 20 s without a fall.
base: ../../../results/optimization/walk_stage15/best.yaml
parameters:
  lambda_stance_IP: {value: 0.03, range: [-0.15, 0.15]}
  stance_sweep_H: {value: 0.08, range: [0, 0.3]}
  G_tilt_roll: {value: 21.992471783291744, range: [0, 80]}
  G_tilt_roll_rate: {value: 1.9586920422030563, range: [0, 8]}
  swing_min_airborne: {value: 0.0, range: [0, 0.16]}
