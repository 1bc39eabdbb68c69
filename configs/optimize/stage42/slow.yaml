# Stage 42: stage 38's slow (its CPG input, configs/models/cat_walking_ef2.yaml, 20 solver iterations).
base: ../../../results/optimization/walk_stage38/best_scenarios/slow.yaml
