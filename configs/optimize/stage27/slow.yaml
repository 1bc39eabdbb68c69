# Stage 27: stage 25's slow (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage25/best_scenarios/slow.yaml
