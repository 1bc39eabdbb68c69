# Stage 5's walk (its CPG input) as stage 10's start, with the RG period 1.1 s (docs/results.md).
base: ../../../results/optimization/walk_stage5/best_scenarios/walk.yaml
controller:
  cpg:
    period: 1.1
