# Stage 20: stage 15's slow walk on the 20-degree model (configs/models/cat_walking_wide.yaml), its
# RG drive at the walk's 0.854 (stage 15: 0.997). On stage 19's start the slow walk falls at
# 7.5 s with drive 1.0 (1.7 s with the torso 10 % heavier): an early-landed hind leg is pushed
# further back before its extensor phase. At 0.854 it survives 20 s in all four variants.
base: ../../../results/optimization/walk_stage15/best_scenarios/slow.yaml
model: ../../models/cat_walking_wide.yaml
controller:
  cpg:
    drive: 0.8539026478706241
