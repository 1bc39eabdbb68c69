# Stage 12's search space (configs/optimize/walk_stage12.yaml): configs/params/walking_space.yaml
# with options.stretch_rectification: positive_part, i.e. every "(l - l_off)" of the reflex laws
# counts only a stretch (docs/model.md, stretch_rectification). One at a time on stage 10's
# answer (20 s): walk 0.246 m/s with 0.272 m strides and 19/11 forefoot short lift-offs (from
# 0.208, 0.232 m and 79/77), but it falls at 11.7 s from 5 and 12 mm; from 2 mm it survives
# (0.234 m/s). The trot slows to 0.152 m/s; the slow walk falls at 3.3 s.
base: ../../params/walking_space.yaml
options:
  stretch_rectification: positive_part
