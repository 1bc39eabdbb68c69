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
    distance: 1.2452379164302487
    mean_speed: 0.24904758328604976
    steady_speed: 0.30224556752789106
    fell: false
    t_stop: 5
    torso_ax_range: [-3.25352258782452, 3.4837946233557404]
    torso_ax_rms: 1.169830691322621
    torso_height_mean: 0.231358550843769
    F1: 17898.957601631708
    F2: 1846.9377172637428
    f_stim: 6803.715930236684
    f_fall: 0
    f_dis: 1.7547620835697513
    f_osc: 918.4688586318714
    stride_frequency: 1.2121212121213456
    strides: 2
    duty_factor: {LF: 0.6527545909849749, RF: 0.6143572621035058, LH: 0.7061769616026711, RH: 0.6828046744574291}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.9340583304284502
    mean_speed: 0.18681166608569005
    steady_speed: 0.2151246573425723
    fell: false
    t_stop: 5
    torso_ax_range: [-4.7109464045256955, 5.588000226204237]
    torso_ax_rms: 1.7794967969976008
    torso_height_mean: 0.22755025589618774
    F1: 24045.06454587118
    F2: 2569.048821360304
    f_stim: 6726.231154440186
    f_fall: 0
    f_dis: 2.06594166957155
    f_osc: 1279.524410680152
    stride_frequency: 1.0050251256281573
    strides: 2
    duty_factor: {LF: 0.7429048414023373, RF: 0.7495826377295493, LH: 0.6961602671118531, RH: 0.5976627712854758}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 1.885281215861809
    mean_speed: 0.3770562431723618
    steady_speed: 0.4078802294816467
    fell: false
    t_stop: 5
    torso_ax_range: [-6.1230107022260505, 3.4607586591139605]
    torso_ax_rms: 2.0098168279878976
    torso_height_mean: 0.22879853006961723
    F1: 6646.28512847696
    F2: 2953.5562964203837
    f_stim: 6646.28512847696
    f_fall: 0
    f_dis: 1.114718784138191
    f_osc: 1476.7781482101918
    stride_frequency: 2.1052631578940337
    strides: 6
    duty_factor: {LF: 0.6093489148580968, RF: 0.5826377295492488, LH: 0.7378964941569283, RH: 0.7662771285475793}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 8, F1_min: 50994.20829000077, F2_min: 3562.598938890153}
    16: {front_size: 22, F1_min: 46758.314291734365, F2_min: 2327.7594274106323}
    32: {front_size: 32, F1_min: 41737.01527589089, F2_min: 576.1217457793064}
    48: {front_size: 32, F1_min: 41737.01527589089, F2_min: 576.1217457793064}
    64: {front_size: 32, F1_min: 41737.01527589089, F2_min: 576.1217457793064}
