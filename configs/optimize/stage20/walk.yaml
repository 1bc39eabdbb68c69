# Stage 20: stage 15's walk (its CPG input) on the 20-degree model (configs/models/cat_walking_wide.yaml).
base: ../../../results/optimization/walk_stage15/best_scenarios/walk.yaml
model: ../../models/cat_walking_wide.yaml
