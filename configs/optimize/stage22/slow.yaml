# Stage 22: stage 15's slow walk at the shipped walk's period 1.128 s (at its own 1.281 s it falls
# in 6 of 6 starts) on configs/models/cat_walking_ef2.yaml (EF at twice its F_max).
base: ../../../results/optimization/walk_stage15/best_scenarios/slow.yaml
model: ../../models/cat_walking_ef2.yaml
controller:
  cpg:
    period: 1.1276130038637666
