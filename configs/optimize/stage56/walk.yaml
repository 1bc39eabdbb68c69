# Stage 56: stage 49's walk (the shipped set's CPG input, configs/models/cat_walking_ef2.yaml, 20 solver iterations).
base: ../../../results/optimization/walk_stage49/best_scenarios/walk.yaml
