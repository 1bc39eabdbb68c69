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
    distance: 1.2794273024264056
    mean_speed: 0.2558854604852811
    steady_speed: 0.33733899964416114
    fell: false
    t_stop: 5
    torso_ax_range: [-4.733105518372249, 5.950913445739148]
    torso_ax_rms: 1.6635552471738841
    torso_height_mean: 0.23171434500354512
    F1: 17807.55975566317
    F2: 2546.597238585758
    f_stim: 7396.105804191279
    f_fall: 0
    f_dis: 1.7205726975735944
    f_osc: 1268.298619292879
    stride_frequency: 1.369863013698781
    strides: 4
    duty_factor: {LF: 0.6193656093489148, RF: 0.5959933222036727, LH: 0.666110183639399, RH: 0.7078464106844741}
  slow:
    scenario: configs/slow.yaml
    duration: 5
    distance: 0.8863289049590369
    mean_speed: 0.1772657809918074
    steady_speed: 0.2035869713819383
    fell: false
    t_stop: 5
    torso_ax_range: [-6.535225443525238, 5.99527132217314]
    torso_ax_rms: 2.1253391544930653
    torso_height_mean: 0.23249567100670604
    F1: 25467.356352924104
    F2: 2997.629802493264
    f_stim: 7193.93445210484
    f_fall: 0
    f_dis: 2.113671095040963
    f_osc: 1493.814901246632
    stride_frequency: 1.538461538461708
    strides: 5
    duty_factor: {LF: 0.5826377295492488, RF: 0.7412353923205343, LH: 0.6410684474123539, RH: 0.6844741235392321}
  trot:
    scenario: configs/trot.yaml
    duration: 5
    distance: 2.044910334660655
    mean_speed: 0.408982066932131
    steady_speed: 0.5015483439113692
    fell: false
    t_stop: 5
    torso_ax_range: [-4.198248121992765, 3.7243517068042853]
    torso_ax_rms: 1.9465051100063697
    torso_height_mean: 0.23694371508155765
    F1: 8237.420103390687
    F2: 3354.2993165062085
    f_stim: 8237.420103390687
    f_fall: 0
    f_dis: 0.955089665339345
    f_osc: 1677.1496582531042
    stride_frequency: 2.3255813953480606
    strides: 6
    duty_factor: {LF: 0.6093489148580968, RF: 0.5792988313856428, LH: 0.5325542570951586, RH: 0.5242070116861436}
optimization:
  record: results/optimization/fig4_nsga2
  generations:
    0: {front_size: 5, F1_min: 54523.49374831191, F2_min: 4025.8072760739215}
    16: {front_size: 20, F1_min: 44249.7011005493, F2_min: 2387.510103332222}
    32: {front_size: 32, F1_min: 44249.7011005493, F2_min: 669.2789664926745}
    48: {front_size: 32, F1_min: 44249.7011005493, F2_min: 667.7709263598836}
    64: {front_size: 32, F1_min: 38908.71343639642, F2_min: 631.3758113105745}
