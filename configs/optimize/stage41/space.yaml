# Stage 41's search space and start (configs/optimize/walk_stage41.yaml): stage 40's answer with
# seven more values free and one range widened, each starting where stage 40 left it, so the start
# is stage 40's answer exactly. A 1 ms record of stage 39's trot (docs/results.md, "Why the trot's
# hind feet skim"; 20 swings of each hind leg) found BFP's PF burst (PF_2) driving the knee for only
# the first 26 ms (median) of a 222 ms hind swing law, which starts 28 ms after the RG crossing (the
# unload gate); the hip flexor then slides the foot 13 cm forward on the ground and the foot rises 3
# mm only 176 ms into the swing law. The values that time and size that: the share of the RG burst
# the PF neurons see before the swing law starts (pf_stance_drive_H, _F: 1 = as printed, 0 =
# pf_onset: swing_law), the unload gate's threshold and timeout, BFP's swing gain and set point (its
# range widened from [-0.2, 0.05]), and the stance VA's drive from its own foot's load and from the
# RG extensor phase (the landing leg's VA reaches full stimulation 80 ms after touch-down while the
# pelvis drops 0.15 rad).
base: ../../../results/optimization/walk_stage40/best.yaml
parameters:
  swing_onset_unload: {range: [0.05, 0.35]}
  swing_onset_unload_timeout: {range: [0.02, 0.15]}
  G_BFP_Y: {range: [0.1, 3]}
  lambda_BFP: {range: [-0.35, 0.05]}
  G_VA_Fleg: {value: 0, range: [0, 2]}
  G_RG_VA: {value: 0, range: [0, 1]}
  pf_stance_drive_H: {value: 1, range: [0, 1]}
  pf_stance_drive_F: {value: 1, range: [0, 1]}
