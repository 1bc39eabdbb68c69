# felis figures: the numbers behind fig4-fig8 (regenerate: build/felis figures).
# `felis figures --check <this file>` fails when a number drifts beyond check_tolerance:
# |fresh - committed| <= absolute + relative * |committed|; other values must match.
check_tolerance:
  relative: 0.02
  absolute: 0.001
figures:
  fig4_pareto.png: made
  fig5_pf_input.png: made
  fig6_snapshots.png: made
  fig7_torso.png: made
  fig8_torque.png: made
gaits:
  walk:
    scenario: configs/walk.yaml
    duration: 5
    distance: 0.124195
    mean_speed: 0.024839
    steady_speed: 0.0307567
    fell: false
    t_stop: 5
    torso_ax_range: [-2.60826, 2.37353]
    torso_ax_rms: 0.817148
    torso_height_mean: 0.23319
    F1: 39546
    F2: 1489.02
    f_stim: 6029.88
    f_fall: 0
    f_dis: 2.8758
    f_osc: 739.508
    stride_frequency: 1.03093
    strides: 4
    duty_factor: {LF: 0.841402, RF: 0.861436, LH: 0.661102, RH: 0.732888}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.124042
    mean_speed: 0.0248084
    steady_speed: 0.028109
    fell: false
    t_stop: 5
    torso_ax_range: [-2.6497, 2.29211]
    torso_ax_rms: 0.795384
    torso_height_mean: 0.233342
    F1: 39602.1
    F2: 1456.54
    f_stim: 6082.89
    f_fall: 0
    f_dis: 2.87596
    f_osc: 723.268
    stride_frequency: 1.08696
    strides: 4
    duty_factor: {LF: 0.851419, RF: 0.874791, LH: 0.729549, RH: 0.734558}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.228446
    mean_speed: 0.0456891
    steady_speed: 0.0486517
    fell: false
    t_stop: 5
    torso_ax_range: [-1.49984, 2.05399]
    torso_ax_rms: 0.734018
    torso_height_mean: 0.229478
    F1: 35698.6
    F2: 1274.25
    f_stim: 4267.5
    f_fall: 0
    f_dis: 2.77155
    f_osc: 632.125
    stride_frequency: 1.51515
    strides: 4
    duty_factor: {LF: 0.642738, RF: 0.572621, LH: 0.607679, RH: 0.691152}
optimization:
  record: results/optimization/table1-short
  generations:
    0: {front_size: 15, F1_min: 99073.7, F2_min: 130.471}
    15: {front_size: 64, F1_min: 98100.1, F2_min: 104.793}
    30: {front_size: 64, F1_min: 97934.2, F2_min: 94.5962}
    45: {front_size: 64, F1_min: 97746.4, F2_min: 76.1164}
    60: {front_size: 64, F1_min: 97691, F2_min: 71.6699}
