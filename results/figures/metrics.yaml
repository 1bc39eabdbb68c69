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
    distance: 0.135531
    mean_speed: 0.162702
    steady_speed: 0
    fell: true
    t_stop: 0.833
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34857
    F2: 145.85
    f_stim: 1484.23
    f_fall: 83.34
    f_dis: 2.86447
    f_osc: 116.449
    stride_frequency: 0
    strides: 0
    duty_factor: {LF: 0, RF: 0, LH: 0, RH: 0}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.135085
    mean_speed: 0.162362
    steady_speed: 0
    fell: true
    t_stop: 0.832
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34864.9
    F2: 145.844
    f_stim: 1483.25
    f_fall: 83.36
    f_dis: 2.86491
    f_osc: 116.464
    stride_frequency: 0
    strides: 0
    duty_factor: {LF: 0, RF: 0, LH: 0, RH: 0}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.138103
    mean_speed: 0.179121
    steady_speed: 0
    fell: true
    t_stop: 0.771
    fall_reason: 'body contact'
    torso_ax_range: [0, 0]
    torso_ax_rms: 0
    torso_height_mean: 0
    F1: 34702.3
    F2: 137.811
    f_stim: 1379.81
    f_fall: 84.58
    f_dis: 2.8619
    f_osc: 110.736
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
