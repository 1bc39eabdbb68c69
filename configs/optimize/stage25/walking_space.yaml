# Stage 25's search space (configs/optimize/walk_stage25.yaml): stage 24's answer
# (results/optimization/walk_stage24/best.yaml) with the same free parameters, plus the landing
# (options.swing_landing: all; docs/model.md "Landing"): a swing law whose RG burst ends with the
# foot in the air goes on, holding the reach set points, until touch-down or the leg pair's
# timeout. The forelimbs start at 0.02 s, nearly no landing, because a forelimb landing of 0.07 s
# or more broke the trot's diagonal phases (0.30-0.45 cycle) in a scan of stage 24's set; the hind
# legs start at 0.07 s, with which stage 24's set survived all six start variants in every gait.
base: ../../../results/optimization/walk_stage24/best.yaml
parameters:
  swing_landing_timeout_H: {value: 0.07, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.02, range: [0, 0.15]}
options:
  swing_landing: all
