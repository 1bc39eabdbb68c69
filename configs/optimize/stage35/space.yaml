# Stage 35's search space and start (configs/optimize/walk_stage35.yaml): stage 34's answer
# (results/optimization/walk_stage34/best.yaml) with the hind VA silent through the flexor phase of
# swing (options.va_swing_reflex: silent; docs/model.md, "The hind VA's swing reflex"), the reach
# phase starting later (swing_reach_onset 0.7 in place of 0.598: with silent, 0.598 let the walk
# fall from 3 of 5 starts, 0.7 from none), and eq 14's G_VA_Y free in its Table I range.
base: ../../../results/optimization/walk_stage34/best.yaml
parameters:
  swing_reach_onset: {value: 0.7, range: [0.2, 1]}
  G_VA_Y: {value: 0.2666916168710166, range: [0.1, 1.0], paper: 0.836}
options:
  va_swing_reflex: silent
