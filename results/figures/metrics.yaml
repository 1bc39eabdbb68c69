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
    distance: 0.114508
    mean_speed: 0.0229016
    steady_speed: 0.01901
    fell: false
    t_stop: 5
    torso_ax_range: [-2.07825, 2.33977]
    torso_ax_rms: 0.984651
    torso_height_mean: 0.23272
    F1: 39708.9
    F2: 1671.89
    f_stim: 5999.06
    f_fall: 0
    f_dis: 2.88549
    f_osc: 830.947
    stride_frequency: 0.938967
    strides: 3
    duty_factor: {LF: 0.809683, RF: 0.814691, LH: 0.644407, RH: 0.72788}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.109676
    mean_speed: 0.0219352
    steady_speed: 0.0288606
    fell: false
    t_stop: 5
    torso_ax_range: [-2.27563, 2.09791]
    torso_ax_rms: 0.81978
    torso_height_mean: 0.233144
    F1: 40011.5
    F2: 1467.25
    f_stim: 6204.99
    f_fall: 0
    f_dis: 2.89032
    f_osc: 728.624
    stride_frequency: 1
    strides: 2
    duty_factor: {LF: 0.853088, RF: 0.841402, LH: 0.664441, RH: 0.676127}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.22749
    mean_speed: 0.0454979
    steady_speed: 0.0481849
    fell: false
    t_stop: 5
    torso_ax_range: [-1.70863, 2.19983]
    torso_ax_rms: 0.744671
    torso_height_mean: 0.229526
    F1: 35880.9
    F2: 1246.69
    f_stim: 4430.73
    f_fall: 0
    f_dis: 2.77251
    f_osc: 618.346
    stride_frequency: 1.51515
    strides: 4
    duty_factor: {LF: 0.652755, RF: 0.584307, LH: 0.63773, RH: 0.699499}
optimization:
  record: results/optimization/table1-short
  generations:
    0: {front_size: 15, F1_min: 99073.7, F2_min: 130.471}
    15: {front_size: 64, F1_min: 98100.1, F2_min: 104.793}
    30: {front_size: 64, F1_min: 97934.2, F2_min: 94.5962}
    45: {front_size: 64, F1_min: 97746.4, F2_min: 76.1164}
    60: {front_size: 64, F1_min: 97691, F2_min: 71.6699}
