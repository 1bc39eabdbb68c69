# Stage 62: stage 61's slow (its answer's CPG input, configs/models/cat_walking_ef2.yaml, 20 solver iterations).
base: ../../../results/optimization/walk_stage61/best_scenarios/slow.yaml
