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
    distance: 1.5633796747208049
    mean_speed: 0.31267593494416096
    steady_speed: 0.38941197960589335
    fell: false
    t_stop: 5
    torso_ax_range: [-6.319463033922934, 5.0353334829128515]
    torso_ax_rms: 1.785804270830289
    torso_height_mean: 0.22536858338605126
    F1: 11217.333714055967
    F2: 2755.7000432813597
    f_stim: 6484.927208472064
    f_fall: 0
    f_dis: 1.4366203252791951
    f_osc: 1372.8500216406799
    stride_frequency: 1.2578616352201344
    strides: 3
    duty_factor: {LF: 0.6911519198664441, RF: 0.6477462437395659, LH: 0.7646076794657763, RH: 0.7813021702838063}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 1.3004457269494833
    mean_speed: 0.2600891453898967
    steady_speed: 0.330169298704169
    fell: false
    t_stop: 5
    torso_ax_range: [-6.308209512327223, 5.927427822171116]
    torso_ax_rms: 1.8592398833140793
    torso_height_mean: 0.22398952083651708
    F1: 16393.606853483507
    F2: 2536.6069576116593
    f_stim: 6402.521392473174
    f_fall: 0
    f_dis: 1.6995542730505167
    f_osc: 1263.3034788058296
    stride_frequency: 0.9259259259260278
    strides: 2
    duty_factor: {LF: 0.5959933222036727, RF: 0.7028380634390651, LH: 0.7495826377295493, RH: 0.7996661101836394}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 2.1212641379243253
    mean_speed: 0.42425282758486504
    steady_speed: 0.4809124547596762
    fell: false
    t_stop: 5
    torso_ax_range: [-4.032723799574711, 2.4103610417797294]
    torso_ax_rms: 1.5514612726591563
    torso_height_mean: 0.2281646083131774
    F1: 6267.935376772079
    F2: 2492.600419022326
    f_stim: 6267.935376772079
    f_fall: 0
    f_dis: 0.8787358620756747
    f_osc: 1246.300209511163
    stride_frequency: 1.999999999999332
    strides: 5
    duty_factor: {LF: 0.6043405676126878, RF: 0.5959933222036727, LH: 0.664440734557596, RH: 0.6260434056761269}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 5, F1_min: 41895.58406377416, F2_min: 3760.277115325688}
    16: {front_size: 32, F1_min: 41132.02129732003, F2_min: 702.2009407997244}
    32: {front_size: 32, F1_min: 41132.02129732003, F2_min: 702.2009407997244}
    48: {front_size: 32, F1_min: 41132.02129732003, F2_min: 666.2129026944411}
    64: {front_size: 32, F1_min: 41132.02129732003, F2_min: 660.9192563446566}
