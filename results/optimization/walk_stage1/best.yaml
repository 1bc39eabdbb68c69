# Made by: felis optimize configs/optimize/walk_stage1.yaml --set generations=52
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage1': CMA-ES, the best candidate evaluated in the whole run.
# cost = 80.90808047662414, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.08691479418189241, slow.phase_error = 0.0802484599388118, trot.phase_error = 0.20518300157695724, walk.steady_speed = 0.21210140946815761, slow.steady_speed = 0.14516599440875336, trot.steady_speed = 0.3195090171355849, speed_order[walk>slow] = -0.030643916457215925, speed_order[trot>walk] = -0.05438225530038787, slow.cycle = 1.0800000000003607, walk.cycle = 1.0200000000003406, trot.cycle = 0.5799999999999361, walk.stride_length = 0.216343437657593, slow.stride_length = 0.15677927396150598, walk.duty_factor = 0.8031693077564637, slow.duty_factor = 0.8331943286071727, trot.duty_factor = 0.7581317764804003, walk.foot_clearance = 0.008256039930955581, slow.foot_clearance = 0.0036843524753432592, trot.foot_clearance = 0.005370090824187522, walk.forward_fraction = 1, slow.forward_fraction = 0.9166666666666666, trot.forward_fraction = 1
# Generation 52, seed 1, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage1/ by default).
parameters:
  phi_1_H: {value: 22.43152214008423, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 2.2757498200825275, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -14.999540309794819, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 12.981291703488038, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 15.647046839062993, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 26.39785628596232, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 8.13518371067984, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 40.25961667227034, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 0.2025476282918633, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.693930230657466, range: [0, 4]}
  G_BFA_L: {value: 811.8139532695701, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 947.1869538899019, range: [0, 1100]}
  l_off_BFA: {value: 0.0003049332394850727, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 0.8335931461066335, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.5906278819556989, range: [0, 3]}
  C_BFP_s: {value: 0.6715360521917999, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.4976426967765211, range: [0, 1]}
  G_IP_Y: {value: 0.06604030539757905, range: [0, 1]}
  G_BFA_LS: {value: 182.7033915059015, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 81.26600525977366, range: [0, 400]}
  G_VA_Y: {value: 0.4893798280619607, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8662159551882954, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.03991284533598135, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.01801425098033839, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 4.917584827784047, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 112.42419288769719, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.2, range: [50, 150]}
  l_off_SF: {value: 0.0002615405399657884, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.937454370716175, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 122.98314998759344, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 1.3961474393756523, range: [0, 7]}
  C_EE: {value: 0.8, range: [0, 0.8], paper: 0.73}
  G_WF_F: {value: 0.7496815602689387, range: [0, 1]}
  C_WF: {value: 0.35798914505880397, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.1580332941388971, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.19789734717932078, range: [0, 1]}
  G_EF_Y: {value: 0.26036481604957573, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.12463134853813847, range: [0, 1]}
  G_EF_L: {value: 0, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 194.67449274464877, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.42285246293445505, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.20516532720763125, range: [0, 1]}
  S0_IP: {value: 0, range: [0, 0.7]}
  S0_BFA: {value: 0.2999203535287735, range: [0, 0.7]}
  S0_BFP: {value: 0.24484302384711698, range: [0, 0.7]}
  S0_VA: {value: 0.40207458671947754, range: [0, 0.7]}
  S0_SF: {value: 0.08669203709153478, range: [0, 0.7]}
  S0_SE: {value: 0.08157632667314771, range: [0, 0.7]}
  S0_EF: {value: 0.25840232459494106, range: [0, 0.7]}
  S0_EE: {value: 0.40752635277112104, range: [0, 0.7]}
  S0_WF: {value: 0.1501305661986273, range: [0, 0.7]}
  S0_WE: {value: 0.1646458964135349, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0}
  G_stance_L: {value: 28.968574624101702, range: [5, 100]}
  G_stance_V: {value: 0.7784016029491136, range: [0, 2]}
  G_stance_Lp: {value: 20.944979134217604, range: [0, 60]}
  G_stance_Vp: {value: 0.8861924564694057, range: [0, 2]}
  G_swing_L: {value: 15.740127920384516, range: [5, 80]}
  G_swing_V: {value: 1.0050002789790682, range: [0, 2]}
  G_tilt_roll: {value: 23.457173550586873, range: [0, 30]}
  G_tilt_pitch: {value: 0.83920373999533, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.15403579156127337, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  lambda_IP: {value: -0.07204722343148244, range: [-0.2, 0]}
  lambda_BFA: {value: 0.05755575612055666, range: [0, 0.2]}
  lambda_VA: {value: 0.11335665859681766, range: [0, 0.2]}
  lambda_BFP: {value: -0.01897058046902511, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.05453436062963632, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.059056732441192104, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.1272307320861312, range: [-0.2, 0]}
  lambda_EE: {value: 0.12320867702448976, range: [0, 0.2]}
  lambda_WF: {value: 0.06768133697346547, range: [-0.12, 0.12]}
  lambda_WE: {value: -0.10327513413206386, range: [-0.12, 0.12]}
  lambda_stance_IP: {value: -0.026675494032531423, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.05348976582702904, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.10969608333220564, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.003805980876986987, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.05324173200481472, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07177258267149066, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.0249548653326328, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.013726800482674353, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.0761568510553956, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.049261546825294926, range: [-0.15, 0.15]}
  G_tilt_roll_rate: {value: 1.6072199071975533, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.1962890348006678, range: [0, 2]}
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
