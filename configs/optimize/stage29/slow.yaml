# Stage 29: stage 28's slow (its CPG input and configs/models/cat_walking_ef2.yaml).
base: ../../../results/optimization/walk_stage28/best_scenarios/slow.yaml
