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
    distance: 0.4412486549724184
    mean_speed: 0.08824973099448367
    steady_speed: 0.11444542053017069
    fell: false
    t_stop: 5
    torso_ax_range: [-1.9409305638216994, 3.179236985069911]
    torso_ax_rms: 0.8336486620250719
    torso_height_mean: 0.22767049457035263
    F1: 33344.03279809008
    F2: 1304.8114104126041
    f_stim: 6169.005897538445
    f_fall: 0
    f_dis: 2.5587513450275816
    f_osc: 647.4057052063021
    stride_frequency: 1.0526315789470242
    strides: 3
    duty_factor: {LF: 0.8998330550918197, RF: 0.9348914858096828, LH: 0.8146911519198664, RH: 0.8313856427378965}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.3451163483067489
    mean_speed: 0.06902326966134978
    steady_speed: 0.09444120548136378
    fell: false
    t_stop: 5
    torso_ax_range: [-3.1530155381643774, 2.7835123943724756]
    torso_ax_rms: 1.1004883439292161
    torso_height_mean: 0.22770510992784931
    F1: 35321.983071290066
    F2: 1623.3688628559455
    f_stim: 6224.31003742504
    f_fall: 0
    f_dis: 2.6548836516932512
    f_osc: 806.6844314279728
    stride_frequency: 0.9132420091322818
    strides: 2
    duty_factor: {LF: 0.8313856427378965, RF: 0.8447412353923205, LH: 0.7712854757929883, RH: 0.8313856427378965}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 1.2372778566584035
    mean_speed: 0.2474555713316807
    steady_speed: 0.32386589082725387
    fell: false
    t_stop: 5
    torso_ax_range: [-2.4130970480071623, 2.8078668516084093]
    torso_ax_rms: 0.8180483232273501
    torso_height_mean: 0.22470570762352043
    F1: 17397.968989381585
    F2: 1383.065391203221
    f_stim: 6143.526122549653
    f_fall: 0
    f_dis: 1.7627221433415965
    f_osc: 686.5326956016105
    stride_frequency: 1.754385964912474
    strides: 5
    duty_factor: {LF: 0.5909849749582637, RF: 0.656093489148581, LH: 0.7245409015025042, RH: 0.7495826377295493}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 8, F1_min: 87572.31445014945, F2_min: 1515.815336698761}
    16: {front_size: 32, F1_min: 81254.20029087036, F2_min: 254.22999746946584}
    32: {front_size: 32, F1_min: 79044.2697082446, F2_min: 185.27193752655182}
    48: {front_size: 32, F1_min: 79044.2697082446, F2_min: 181.8672183294354}
    64: {front_size: 32, F1_min: 73307.61575326859, F2_min: 168.64327003085384}
