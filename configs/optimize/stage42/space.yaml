# Stage 42's search space and start (configs/optimize/walk_stage42.yaml): the shipped set (stage
# 38's answer) with stage 41's seven values freed and lambda_BFP's range widened, each starting
# where it changes nothing, so the start is stage 38's answer exactly
# (configs/optimize/stage41/space.yaml says why each). On stage 38's set pf_stance_drive_H 0.8 alone
# cut the walk's short lift-offs from 5-29 to 2-11 a foot and left its speeds within a few per cent
# (20 s, 2026-12-21).
base: ../../../results/optimization/walk_stage38/best.yaml
parameters:
  swing_onset_unload: {range: [0.05, 0.35]}
  swing_onset_unload_timeout: {range: [0.02, 0.15]}
  G_BFP_Y: {range: [0.1, 3]}
  lambda_BFP: {range: [-0.35, 0.05]}
  G_VA_Fleg: {value: 0, range: [0, 2]}
  G_RG_VA: {value: 0, range: [0, 1]}
  pf_stance_drive_H: {value: 1, range: [0, 1]}
  pf_stance_drive_F: {value: 1, range: [0, 1]}
