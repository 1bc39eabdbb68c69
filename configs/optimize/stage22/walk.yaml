# Stage 22: stage 15's walk on configs/models/cat_walking_ef2.yaml (EF at twice its F_max).
base: ../../../results/optimization/walk_stage15/best_scenarios/walk.yaml
model: ../../models/cat_walking_ef2.yaml
controller:
  cpg:
    period: 0.85
