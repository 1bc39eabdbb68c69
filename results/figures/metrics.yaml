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
    distance: 0.129714
    mean_speed: 0.179908
    steady_speed: 0
    fell: true
    t_stop: 0.721
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34762.5
    F2: 135.388
    f_stim: 1271.17
    f_fall: 85.58
    f_dis: 2.87029
    f_osc: 109.586
    stride_frequency: 0
    strides: 0
    duty_factor: {LF: 0, RF: 0, LH: 0, RH: 0}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.129766
    mean_speed: 0.179981
    steady_speed: 0
    fell: true
    t_stop: 0.721
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34761.1
    F2: 135.507
    f_stim: 1270.87
    f_fall: 85.58
    f_dis: 2.87023
    f_osc: 109.689
    stride_frequency: 0
    strides: 0
    duty_factor: {LF: 0, RF: 0, LH: 0, RH: 0}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.137572
    mean_speed: 0.188972
    steady_speed: 0
    fell: true
    t_stop: 0.728
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34604
    F2: 147.998
    f_stim: 1270.04
    f_fall: 85.44
    f_dis: 2.86243
    f_osc: 120.46
    stride_frequency: 0
    strides: 0
    duty_factor: {LF: 0, RF: 0, LH: 0, RH: 0}
optimization:
  record: results/optimization/table1-short
  generations:
    0: {front_size: 15, F1_min: 99073.7, F2_min: 130.471}
    15: {front_size: 64, F1_min: 98100.1, F2_min: 104.793}
    30: {front_size: 64, F1_min: 97934.2, F2_min: 94.5962}
    45: {front_size: 64, F1_min: 97746.4, F2_min: 76.1164}
    60: {front_size: 64, F1_min: 97691, F2_min: 71.6699}
