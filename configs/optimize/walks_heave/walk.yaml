# walks_heave: stage 56's walk (its answer's CPG input).
base: ../../../results/optimization/walk_stage56/best_scenarios/walk.yaml
