# Stage 32: stage 30's trot (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage30/best_scenarios/trot.yaml
