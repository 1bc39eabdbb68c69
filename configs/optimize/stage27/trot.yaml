# Stage 27: stage 26's trot (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage26/best_scenarios/trot.yaml
