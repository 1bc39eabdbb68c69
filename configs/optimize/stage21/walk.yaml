# Stage 21: stage 15's walk at a CPG period of 0.85 s (stage 15: 1.128 s). On stage 15's set it
# walks 0.25-0.32 m/s in all four variants of walk_stage21.yaml (20 s, 2026-12-20).
base: ../../../results/optimization/walk_stage15/best_scenarios/walk.yaml
controller:
  cpg:
    period: 0.85
