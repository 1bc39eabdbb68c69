# Stage 32: stage 30's walk (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage30/best_scenarios/walk.yaml
