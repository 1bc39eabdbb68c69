# Stage 16's search space (configs/optimize/walk_stage16.yaml): stage 12's space with
# swing_min_airborne free (docs/model.md, "Four parameters"). Stage 15's trot steps twice per RG
# cycle with its hind feet: a lift of 35-70 ms inside the swing law, then 85-120 ms under the
# stance law after the burst (results/optimization/walk_stage15/README.md). Holding the swing law
# until the foot has flown this long is the model's remedy; its start (0.08 s) is the middle of a
# cat's hind swing's first half.
base: ../stage12/walking_space.yaml
parameters:
  swing_min_airborne: {value: 0.08, range: [0.0, 0.16]}
