# Stage 30: stage 29's walk (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage29/best_scenarios/walk.yaml
