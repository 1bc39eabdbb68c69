# Stage 25: stage 24's trot (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage24/best_scenarios/trot.yaml
