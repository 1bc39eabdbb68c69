# Stage 5's slow (its CPG input) as stage 10's start, with the RG period 1.4 s (docs/results.md).
base: ../../../results/optimization/walk_stage5/best_scenarios/slow.yaml
controller:
  cpg:
    period: 1.4
