# Stage 5's trot (its CPG input) as stage 10's start, with the RG period 0.5748655152592044 s (docs/results.md).
base: ../../../results/optimization/walk_stage5/best_scenarios/trot.yaml
controller:
  cpg:
    period: 0.5748655152592044
