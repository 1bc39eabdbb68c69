# Stage 22: stage 15's trot on configs/models/cat_walking_ef2.yaml (EF at twice its F_max).
base: ../../../results/optimization/walk_stage15/best_scenarios/trot.yaml
model: ../../models/cat_walking_ef2.yaml
controller:
  cpg:
    period: 0.5
