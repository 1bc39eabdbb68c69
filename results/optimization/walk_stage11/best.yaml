# Made by: felis optimize configs/optimize/walk_stage11.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage11': CMA-ES, the best candidate evaluated in the whole run.
# cost = 505.2070454494196, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.01335343262298605, slow.phase_error = 0.056062624057683696, trot.phase_error = 0.15394557332092412, walk.steady_speed = 0.21869447342159765, slow.steady_speed = 0.16113016020026905, trot.steady_speed = 0.33751586763034114, speed_order[walk>slow] = -0.01728177317126134, speed_order[trot>walk] = -0.06414777585334408, slow.cycle = 1.3700000000000037, walk.cycle = 1.1299999999998755, trot.cycle = 0.589999999999673, walk.stride_length = 0.24712475496637812, slow.stride_length = 0.22074831947436918, walk.duty_factor = 0.7335, slow.duty_factor = 0.842, trot.duty_factor = 0.744, walk.foot_clearance = 0.009161629807392753, slow.foot_clearance = 0.007767844449557969, trot.foot_clearance = 0.011635187486049728, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 44, slow.short_liftoffs = 29, trot.short_liftoffs = 17
# Generation 50, seed 11, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage11/ by default).
parameters:
  phi_1_H: {value: 5.453039069929203, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 21.591665499788352, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -17.67377764925938, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 7.247836327335507, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 42.33706708125644, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 26.73483557187373, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 20.67818756353482, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 43.668984384502444, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.2039717156806653, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.8825656995003632, range: [0, 4]}
  G_BFA_L: {value: 943.5129978939957, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 874.2563445860534, range: [0, 1100]}
  l_off_BFA: {value: 0.0002995395996132997, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.4493702758326503, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.6220636407956293, range: [0, 3]}
  C_BFP_s: {value: 0.21987868245326164, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.48498656628924663, range: [0, 1]}
  G_IP_Y: {value: 0.0968877901411105, range: [0, 1]}
  G_BFA_LS: {value: 190.26927695419516, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 150.59275535233468, range: [0, 400]}
  G_VA_Y: {value: 0.29332710669455914, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9531272981606428, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.005339924275747114, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.10524942324542616, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.477334987909584, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 98.01633187906359, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 60.63823501329454, range: [50, 150]}
  l_off_SF: {value: 0.0002767568408983231, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.2378021332329516, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 127.23919814710594, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.8684393029742742, range: [0, 7]}
  C_EE: {value: 0.8507909993520124, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.7613185191355555, range: [0, 1]}
  C_WF: {value: 0.3146411360405718, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.22026642550468628, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.047773337969805145, range: [0, 1]}
  G_EF_Y: {value: 0.42656564520959334, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.25529612459326384, range: [0, 1]}
  G_EF_L: {value: 62.08518835677374, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 422.33166290945974, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.39869345230014797, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.19003607218336155, range: [0, 1]}
  S0_IP: {value: 0.06888554146875561, range: [0, 0.7]}
  S0_BFA: {value: 0.32733756199207964, range: [0, 0.7]}
  S0_BFP: {value: 0.16976396373693514, range: [0, 0.7]}
  S0_VA: {value: 0.3786688538760803, range: [0, 0.7]}
  S0_SF: {value: 0.035489823592844985, range: [0, 0.7]}
  S0_SE: {value: 0.034900104585409646, range: [0, 0.7]}
  S0_EF: {value: 0.34220290967232514, range: [0, 0.7]}
  S0_EE: {value: 0.30290792527318605, range: [0, 0.7]}
  S0_WF: {value: 0.28549338775926486, range: [0, 0.7]}
  S0_WE: {value: 0.06410673392483342, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.19862292712379986, range: [0, 1]}
  G_stance_L: {value: 15.780688897152526, range: [5, 100]}
  G_stance_V: {value: 0.6774369538078642, range: [0, 2]}
  G_stance_Lp: {value: 31.601362456529053, range: [0, 60]}
  G_stance_Vp: {value: 0.806814684664877, range: [0, 2]}
  G_swing_L: {value: 5.539494178367398, range: [5, 80]}
  G_swing_V: {value: 0.5186773330522045, range: [0, 2]}
  G_tilt_roll: {value: 21.75112867772486, range: [0, 30]}
  G_tilt_pitch: {value: 1.546562458736842, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1911756152275417, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.11038002449842851, range: [0.03, 1]}
  lambda_IP: {value: -0.08707834019415223, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06783370002337635, range: [0, 0.2]}
  lambda_VA: {value: 0.12200471697874711, range: [0, 0.2]}
  lambda_BFP: {value: -0.10130068932023534, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.10049429512792318, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.05561594316193698, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.16193563587879586, range: [-0.4, 0]}
  lambda_EE: {value: 0.0619652678173061, range: [0, 0.4]}
  lambda_WF: {value: 0.10769143530006034, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.15481190727974098, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.050178486308854006, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.11025130977040022, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.08512493137106185, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.014335970859565327, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03807375819129256, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07282031662499322, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.04916023455420061, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04614729534684767, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.04268441910204983, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.07506465504386939, range: [0, 1]}
  stance_sweep_H: {value: 0.010807602883964783, range: [0, 0.3]}
  stance_sweep_F: {value: 0.018168759278987947, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.8997889323930133, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.1496434198418091, range: [0, 2]}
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
  stretch_rectification: none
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
