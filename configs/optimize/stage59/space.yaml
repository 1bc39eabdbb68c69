# Stage 59's search space and start (configs/optimize/walk_stage59.yaml): stage 56's answer with the
# heave reflex's gain set by the CPG drive (heave_drive_slope, new; docs/model.md). Started at
# G_heave_rate 1.149 s/m and slope 8.44, which keep stage 56's trot gain (3.04 s/m at its drive
# 1.195) and give its slow walk (drive 0.933) 0.50 s/m and its walk (0.778) none. Measured on that
# start (20 s from 5 mm, 2026-12-25): walk 0.315 m/s (stage 56: 0.299), slow 0.198 (0.176) with
# 0.182 m strides (0.161), trot 0.496 (the same) with 0 1 0 0 short lift-offs; the walk's hind
# feet make 34 and 23 (20 and 21).
base: ../../../results/optimization/walk_stage56/best.yaml
parameters:
  G_heave_rate: {value: 1.149, range: [0, 10]}
  heave_drive_slope: {value: 8.44, range: [0, 20]}
