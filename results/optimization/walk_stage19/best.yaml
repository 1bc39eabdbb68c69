# Made by: felis optimize configs/optimize/walk_stage19.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage19': CMA-ES, the best candidate evaluated in the whole run.
# cost = 838.8971256261084, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.09294301853337572, slow.phase_error = 0.0816465387232066, trot.phase_error = 0.17390747120615135, walk.steady_speed = 0.17263961774057474, slow.steady_speed = 0.16238527101871855, trot.steady_speed = 0.2493986067379484, speed_order[walk>slow] = 0.03034197103282346, speed_order[trot>walk] = -0.033599084562229986, slow.cycle = 1.2349999999993155, walk.cycle = 0.9149999999995765, trot.cycle = 0.4999999999997229, walk.stride_length = 0.15796525023255276, slow.stride_length = 0.20054580970800626, walk.duty_factor = 0.7176993609335927, slow.duty_factor = 0.7471519866629619, trot.duty_factor = 0.7699360933592665, walk.foot_clearance = 0.006069830738662478, slow.foot_clearance = 0.00860589212755738, trot.foot_clearance = 0.008237107156092379, walk.forward_fraction = 0.9583333333333334, slow.forward_fraction = 0.9083333333333333, trot.forward_fraction = 0.9916666666666667, walk.short_liftoffs = 71, slow.short_liftoffs = 79, trot.short_liftoffs = 51
# Generation 12, seed 19, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage19/ by default).
parameters:
  phi_1_H: {value: 12.790116657682214, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 18.288023403573536, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -15.406447779299127, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 0.6032271353320157, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 57.45871579028104, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 40.078992372206265, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 22.311958760317935, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 51.393780695091, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.6569386369620915, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.697306849134984, range: [0, 4]}
  G_BFA_L: {value: 856.5854336953282, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 884.2613114076205, range: [0, 1100]}
  l_off_BFA: {value: 0.00033752516127188417, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.6187140579881603, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.6983416137907117, range: [0, 3]}
  C_BFP_s: {value: 0.11538322004035229, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.479510105522156, range: [0, 1]}
  G_IP_Y: {value: 0.1719431174491284, range: [0, 1]}
  G_BFA_LS: {value: 192.12944716801385, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 104.08637865734329, range: [0, 400]}
  G_VA_Y: {value: 0.30137782157739196, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8567643857722765, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.026907887570735534, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.12555953175427045, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.096133192006517, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 95.81307995701013, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 55.31337559500921, range: [50, 150]}
  l_off_SF: {value: 0.00028247118999007447, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.647496713885263, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 113.21379666644894, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.8086559644251631, range: [0, 7]}
  C_EE: {value: 0.9068414792142654, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.8748975288230634, range: [0, 1]}
  C_WF: {value: 0.30961315863517364, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.08989976762382014, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.10038409596275039, range: [0, 1]}
  G_EF_Y: {value: 0.3044818326923469, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.23560340984181344, range: [0, 1]}
  G_EF_L: {value: 195.98278301598114, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 430.23983466854116, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.4054335858604517, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.016278660292108803, range: [0, 1]}
  S0_IP: {value: 0.01328621531516191, range: [0, 0.7]}
  S0_BFA: {value: 0.35507134770088095, range: [0, 0.7]}
  S0_BFP: {value: 0.17619206892873548, range: [0, 0.7]}
  S0_VA: {value: 0.29503314672903946, range: [0, 0.7]}
  S0_SF: {value: 0.058671614341163365, range: [0, 0.7]}
  S0_SE: {value: 0.08210443918579564, range: [0, 0.7]}
  S0_EF: {value: 0.3557335074052925, range: [0, 0.7]}
  S0_EE: {value: 0.39110296099865044, range: [0, 0.7]}
  S0_WF: {value: 0.2125321457522945, range: [0, 0.7]}
  S0_WE: {value: 0.03348474772021981, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.2356404860147758, range: [0, 1]}
  G_stance_L: {value: 31.58211809800968, range: [5, 100]}
  G_stance_V: {value: 0.3844265173231357, range: [0, 2]}
  G_stance_Lp: {value: 34.8750200921306, range: [0, 60]}
  G_stance_Vp: {value: 0.37586045398599255, range: [0, 2]}
  G_swing_L: {value: 5, range: [5, 80]}
  G_swing_V: {value: 0.799801502768446, range: [0, 2]}
  G_tilt_roll: {value: 21.083193030289713, range: [0, 80]}
  G_tilt_pitch: {value: 3.283609257729144, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1654954914091908, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.07640735979045456, range: [0.03, 1]}
  lambda_IP: {value: -0.07741092190535549, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08724956386812466, range: [0, 0.2]}
  lambda_VA: {value: 0.12991035123218156, range: [0, 0.2]}
  lambda_BFP: {value: -0.13207935371035687, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.11603507150825752, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.017154897376407168, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.27433700176470416, range: [-0.4, 0]}
  lambda_EE: {value: 0.04603347182876037, range: [0, 0.4]}
  lambda_WF: {value: 0.09818107746689989, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.19098365367720382, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: 0.015369773579514967, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.11423285703244326, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05196015367535836, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.015317474580812842, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.02418812888699339, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07085073799819597, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.049337837584293366, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.03676071430027539, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.01561101865506863, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07241723161140162, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.11524742703387628, range: [0, 1]}
  stance_sweep_H: {value: 0.08343969235156024, range: [0, 0.3]}
  stance_sweep_F: {value: 0.005168172869084345, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.7988836129409664, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.09183325634076002, range: [0, 2]}
  swing_min_airborne: {value: 0.003102654614154732, range: [0, 0.16]}
options:
  stretch_force_combination: product
  interlimb_force_combination: product
  ip_stance_feedback_sign: negative
  ip_stance_offset: l_off_BFA
  se_length_source: SF
  ee_symbols: own
  ee_swing_offset: printed
  force_measure: body_weight
  length_measure: deviation
  stretch_rectification: positive_part
  pf_IP: Y1
  pf_BFP: Y2
  pf_shoulder: Y1
  pf_elbow: Y2
  pf_wrist: Y2
  shared_table_rows: independent
  stance_threshold_unit: body_weight
  swing_onset: cpg
  swing_posture: held
  swing_end: burst
  stretch_reference: standing
  swing_onset_gate: unload
  ef_swing_drive: excitatory
