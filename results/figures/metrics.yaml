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
    distance: 0.10314776071455518
    mean_speed: 0.020629552142911036
    steady_speed: 0.024718667648861107
    fell: false
    t_stop: 5
    torso_ax_range: [-2.6008626976201707, 2.6016537850869996]
    torso_ax_rms: 0.9071311068583141
    torso_height_mean: 0.23272032807699267
    F1: 40172.71644664657
    F2: 1580.2352532342989
    f_stim: 6235.671660937673
    f_fall: 0
    f_dis: 2.8968522392854448
    f_osc: 785.1176266171494
    stride_frequency: 0.9345794392524394
    strides: 2
    duty_factor: {LF: 0.8297161936560935, RF: 0.8764607679465777, LH: 0.6260434056761269, RH: 0.6911519198664441}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.11180248944861758
    mean_speed: 0.022360497889723517
    steady_speed: 0.029024465475422107
    fell: false
    t_stop: 5
    torso_ax_range: [-2.4524030905984735, 2.0908784660463047]
    torso_ax_rms: 0.8216208973802936
    torso_height_mean: 0.23276786803593078
    F1: 40125.22717253485
    F2: 1501.7138157928048
    f_stim: 6361.276961507193
    f_fall: 0
    f_dis: 2.8881975105513824
    f_osc: 745.8569078964024
    stride_frequency: 0.9999999999999214
    strides: 2
    duty_factor: {LF: 0.8564273789649416, RF: 0.8714524207011686, LH: 0.6410684474123539, RH: 0.657762938230384}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.23557329569350574
    mean_speed: 0.04711465913870115
    steady_speed: 0.05262183415001895
    fell: false
    t_stop: 5
    torso_ax_range: [-1.765612134089839, 2.1814746833932475]
    torso_ax_rms: 0.7633521184340629
    torso_height_mean: 0.2298132818622363
    F1: 35679.90848535572
    F2: 1328.8617446744345
    f_stim: 4391.374399225836
    f_fall: 0
    f_dis: 2.7644267043064943
    f_osc: 659.4308723372172
    stride_frequency: 1.5267175572513985
    strides: 4
    duty_factor: {LF: 0.6510851419031719, RF: 0.5909849749582637, LH: 0.6160267111853088, RH: 0.6828046744574291}
optimization:
  record: results/optimization/table1-short
  generations:
    0: {front_size: 15, F1_min: 99073.68446348788, F2_min: 130.47120863146617}
    15: {front_size: 64, F1_min: 98100.11587727473, F2_min: 104.7925393019588}
    30: {front_size: 64, F1_min: 97934.20512617884, F2_min: 94.59623768503332}
    45: {front_size: 64, F1_min: 97746.37464372523, F2_min: 76.11636748989717}
    60: {front_size: 64, F1_min: 97691.03086242973, F2_min: 71.66994062124053}
