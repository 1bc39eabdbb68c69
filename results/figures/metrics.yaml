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
    distance: 1.4824594511734486
    mean_speed: 0.2964918902346897
    steady_speed: 0.3532869912543603
    fell: false
    t_stop: 5
    torso_ax_range: [-6.562386083551708, 8.411095494408327]
    torso_ax_rms: 1.830102363252391
    torso_height_mean: 0.22682954069469816
    F1: 12902.001664491672
    F2: 2797.4642757850243
    f_stim: 6551.190687960642
    f_fall: 0
    f_dis: 1.5175405488265514
    f_osc: 1393.7321378925121
    stride_frequency: 0.6191950464396643
    strides: 2
    duty_factor: {LF: 0.664440734557596, RF: 0.6844741235392321, LH: 0.7345575959933222, RH: 0.7779632721202003}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 1.1553278344226319
    mean_speed: 0.23106556688452637
    steady_speed: 0.28545510723392703
    fell: false
    t_stop: 5
    torso_ax_range: [-7.138965812838826, 7.445044167379222]
    torso_ax_rms: 2.137914938555942
    torso_height_mean: 0.2250428183499731
    F1: 19321.79144336368
    F2: 2666.0438364767524
    f_stim: 6428.348131816316
    f_fall: 0
    f_dis: 1.8446721655773681
    f_osc: 1328.0219182383762
    stride_frequency: 0.9302325581396373
    strides: 2
    duty_factor: {LF: 0.7078464106844741, RF: 0.679465776293823, LH: 0.7429048414023373, RH: 0.7145242070116862}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 1.9726241060782457
    mean_speed: 0.39452482121564914
    steady_speed: 0.4506522462378516
    fell: false
    t_stop: 5
    torso_ax_range: [-5.099801935718983, 3.863897728554777]
    torso_ax_rms: 1.7929602423867006
    torso_height_mean: 0.22727429239598826
    F1: 6273.91181857005
    F2: 2622.470914318264
    f_stim: 6273.91181857005
    f_fall: 0
    f_dis: 1.0273758939217543
    f_osc: 1311.235457159132
    stride_frequency: 1.8691588785048787
    strides: 4
    duty_factor: {LF: 0.6026711185308848, RF: 0.5943238731218697, LH: 0.7111853088480802, RH: 0.662771285475793}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 8, F1_min: 40534.51784988007, F2_min: 3657.616489192063}
    16: {front_size: 32, F1_min: 39631.31435455784, F2_min: 647.0859142488516}
    32: {front_size: 32, F1_min: 39631.31435455784, F2_min: 647.0859142488516}
    48: {front_size: 32, F1_min: 39631.31435455784, F2_min: 639.7257480923387}
    64: {front_size: 32, F1_min: 39631.31435455784, F2_min: 639.7257480923387}
