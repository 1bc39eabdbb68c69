# Stage 17's search space (configs/optimize/walk_stage17.yaml): stage 16's space (stage 12's with
# swing_min_airborne free) with the roll reflex's ranges widened: G_tilt_roll [0, 80] (was
# [0, 30]) and G_tilt_roll_rate [0, 8] s (was [0, 2], where stage 15's answer sat at 1.96). On
# stage 15's answer with lambda_stance_IP -0.02 (a weaker stance hip brake), one change at a
# time, 20 s: the walk falls by rolling over when the hip brake is taken away further; with
# G_tilt_roll_rate 4 the walk makes 0.262 m/s with 0.29 m strides and the slow walk 0.251 m/s,
# both without falling (the trot slows to 0.164).
base: ../stage16/walking_space.yaml
parameters:
  G_tilt_roll: {value: 21.992471783291744, range: [0, 80]}
  G_tilt_roll_rate: {value: 1.9586920422030563, range: [0, 8]}
