# Stage 28: stage 27's slow (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage27/best_scenarios/slow.yaml
