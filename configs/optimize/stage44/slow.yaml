# Stage 44: stage 42's slow (its CPG input, configs/models/cat_walking_ef2.yaml, 20 solver iterations).
base: ../../../results/optimization/walk_stage42/best_scenarios/slow.yaml
