# Stage 33: stage 32's trot (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage32/best_scenarios/trot.yaml
