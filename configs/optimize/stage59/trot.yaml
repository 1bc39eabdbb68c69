# Stage 59: stage 56's trot (its answer's CPG input, configs/models/cat_walking_ef2.yaml, 20 solver iterations).
base: ../../../results/optimization/walk_stage56/best_scenarios/trot.yaml
