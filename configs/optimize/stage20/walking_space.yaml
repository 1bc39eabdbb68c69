# Stage 20's search space (configs/optimize/walk_stage20.yaml): stage 17's space with the stance
# sweep's clock restarted at a stance law begun in the RG flexor tail
# (options.stance_sweep_early_stance: restart; docs/model.md). On stage 19's start (20-degree
# model) restart trots at 0.35 m/s in all four variants (hold_end: 0.28), but the walk falls in
# three of them.
base: ../stage17/walking_space.yaml
options:
  stance_sweep_early_stance: restart
