# Stage 17's start (configs/optimize/walk_stage17.yaml): stage 15's answer
# (results/optimization/walk_stage15/best.yaml, the shipped set) with a weaker stance hip brake
# and a stronger roll-rate reflex. Stage 15's hind stance holds IP at 0.93-1.00 against the
# hip's extension (docs/results.md, "The stance hip brakes"); lambda_stance_IP -0.02 (from
# -0.069) lets the hip extend further before IP's stance stretch reflex saturates it, and
# G_tilt_roll_rate 3 (from 1.96, its old bound 2) counters the roll-over that ends the faster
# walks. swing_min_airborne 0.02 s starts stage 16's remedy for the trot's double step small.
base: ../../../results/optimization/walk_stage15/best.yaml
parameters:
  lambda_stance_IP: {value: -0.02, range: [-0.15, 0.15]}
  G_tilt_roll: {value: 21.992471783291744, range: [0, 80]}
  G_tilt_roll_rate: {value: 3.0, range: [0, 8]}
  swing_min_airborne: {value: 0.02, range: [0, 0.16]}
