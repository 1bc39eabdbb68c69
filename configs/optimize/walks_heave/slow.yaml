# walks_heave: stage 56's slow (its answer's CPG input).
base: ../../../results/optimization/walk_stage56/best_scenarios/slow.yaml
