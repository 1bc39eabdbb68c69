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
    distance: 0.7658833343777103
    mean_speed: 0.15317666687554204
    steady_speed: 0.19398482335823014
    fell: false
    t_stop: 5
    torso_ax_range: [-3.9392059478971286, 4.746650740649555]
    torso_ax_rms: 1.398123491753683
    torso_height_mean: 0.226176550467815
    F1: 27055.798535003814
    F2: 1924.4256150737476
    f_stim: 6373.465222558013
    f_fall: 0
    f_dis: 2.23411666562229
    f_osc: 957.2128075368738
    stride_frequency: 0.9009009009010002
    strides: 3
    duty_factor: {LF: 0.7278797996661102, RF: 0.7161936560934892, LH: 0.7863105175292153, RH: 0.8614357262103506}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.6323626130174541
    mean_speed: 0.12647252260349082
    steady_speed: 0.1849988444222249
    fell: false
    t_stop: 5
    torso_ax_range: [-4.337186086943751, 4.829874010667212]
    torso_ax_rms: 1.499650313819222
    torso_height_mean: 0.2253112540441206
    F1: 29671.24974146389
    F2: 1988.2726327841356
    f_stim: 6318.502001812972
    f_fall: 0
    f_dis: 2.3676373869825458
    f_osc: 989.1363163920678
    stride_frequency: 0.7604562737643077
    strides: 1
    duty_factor: {LF: 0.66110183639399, RF: 0.7395659432387313, LH: 0.8363939899833055, RH: 0.7512520868113522}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 0.9883743578081235
    mean_speed: 0.19767487156162472
    steady_speed: 0.23620714703789522
    fell: false
    t_stop: 5
    torso_ax_range: [-4.251425109442958, 2.832151567118002]
    torso_ax_rms: 1.3501888780618352
    torso_height_mean: 0.2258089526234858
    F1: 22753.05837876952
    F2: 2110.697727064901
    f_stim: 6520.545534931991
    f_fall: 0
    f_dis: 2.0116256421918766
    f_osc: 1050.3488635324504
    stride_frequency: 2.352941176470847
    strides: 6
    duty_factor: {LF: 0.5843071786310517, RF: 0.6076794657762938, LH: 0.7612687813021702, RH: 0.8347245409015025}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 5, F1_min: 95615.24093990974, F2_min: 2697.9040542313496}
    16: {front_size: 32, F1_min: 88568.08257617094, F2_min: 696.564375715498}
    32: {front_size: 32, F1_min: 85794.61231355526, F2_min: 559.1263258323479}
    48: {front_size: 32, F1_min: 84811.03157807075, F2_min: 554.3570734461201}
    64: {front_size: 32, F1_min: 84811.03157807075, F2_min: 553.1868592724999}
