# Made by: felis optimize configs/optimize/walk_stage12.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage12': CMA-ES, the best candidate evaluated in the whole run.
# cost = 459.13297782589683, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.10474958860522254, slow.phase_error = 0.03113512973965027, trot.phase_error = 0.036593989358597645, walk.steady_speed = 0.2067539831189535, slow.steady_speed = 0.18194807068331198, trot.steady_speed = 0.23474369703201517, speed_order[walk>slow] = 0.020681105235186487, speed_order[trot>walk] = 0.023698781866676705, slow.cycle = 1.3150000000002162, walk.cycle = 1.1600000000002852, trot.cycle = 0.5599999999996896, walk.stride_length = 0.239834620418045, slow.stride_length = 0.2392617129485946, walk.duty_factor = 0.819, slow.duty_factor = 0.8045, trot.duty_factor = 0.7135, walk.foot_clearance = 0.01602802187953551, slow.foot_clearance = 0.014082771645059802, trot.foot_clearance = 0.008562786660919112, walk.forward_fraction = 1, slow.forward_fraction = 0.965, trot.forward_fraction = 1, walk.short_liftoffs = 15, slow.short_liftoffs = 20, trot.short_liftoffs = 21
# Generation 50, seed 12, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage12/ by default).
parameters:
  phi_1_H: {value: 8.364453345485405, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 21.522050306512973, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -18.016814094309677, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 3.7853969096130835, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 56.100582399000494, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 34.40282237593926, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 25.707515554305726, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 54.189989140755856, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.3232424829251657, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.525534081180007, range: [0, 4]}
  G_BFA_L: {value: 954.7661236082843, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 919.7054455731156, range: [0, 1100]}
  l_off_BFA: {value: 0.0003039030107762436, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.5643900212602715, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.8635526400131709, range: [0, 3]}
  C_BFP_s: {value: 0.110859520986511, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.541350418130882, range: [0, 1]}
  G_IP_Y: {value: 0.12565284085679068, range: [0, 1]}
  G_BFA_LS: {value: 194.71639932828052, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 152.16929354437215, range: [0, 400]}
  G_VA_Y: {value: 0.2662717529598879, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9475889270263036, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.014018148493945599, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.18056710556335887, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.817100297089771, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 92.1655875820004, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.73702442648694, range: [50, 150]}
  l_off_SF: {value: 0.00029439333466729827, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.5149777837004264, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 125.10780777697182, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.6432134683330772, range: [0, 7]}
  C_EE: {value: 0.9852584826573775, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.8645099649544296, range: [0, 1]}
  C_WF: {value: 0.32262607502281443, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.21978703646559777, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.07007378652511176, range: [0, 1]}
  G_EF_Y: {value: 0.3405321748339685, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.24700050252521835, range: [0, 1]}
  G_EF_L: {value: 78.01310900750619, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 368.3771039736147, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.40842285998662986, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.09928534535093807, range: [0, 1]}
  S0_IP: {value: 0.007148485300175352, range: [0, 0.7]}
  S0_BFA: {value: 0.3167084014200745, range: [0, 0.7]}
  S0_BFP: {value: 0.2030004149704071, range: [0, 0.7]}
  S0_VA: {value: 0.3405749573577615, range: [0, 0.7]}
  S0_SF: {value: 0.04425175646960919, range: [0, 0.7]}
  S0_SE: {value: 0.08481622240218219, range: [0, 0.7]}
  S0_EF: {value: 0.34674494324702204, range: [0, 0.7]}
  S0_EE: {value: 0.4037138125956445, range: [0, 0.7]}
  S0_WF: {value: 0.22683434341542677, range: [0, 0.7]}
  S0_WE: {value: 0.03485635370953301, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.2547649857265718, range: [0, 1]}
  G_stance_L: {value: 22.612196551329422, range: [5, 100]}
  G_stance_V: {value: 0.4523859843191999, range: [0, 2]}
  G_stance_Lp: {value: 37.3961718412601, range: [0, 60]}
  G_stance_Vp: {value: 0.6388509432242221, range: [0, 2]}
  G_swing_L: {value: 7.713376038514179, range: [5, 80]}
  G_swing_V: {value: 0.6824270594645669, range: [0, 2]}
  G_tilt_roll: {value: 23.332763138325017, range: [0, 30]}
  G_tilt_pitch: {value: 3.3870643115663737, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.19896754462163146, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.046774667105240746, range: [0.03, 1]}
  lambda_IP: {value: -0.08118728586830735, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08360266232094107, range: [0, 0.2]}
  lambda_VA: {value: 0.13041782537158292, range: [0, 0.2]}
  lambda_BFP: {value: -0.11354336620406, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.12379957778228022, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.02861989236335456, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.2514214834998198, range: [-0.4, 0]}
  lambda_EE: {value: 0.055377982091020225, range: [0, 0.4]}
  lambda_WF: {value: 0.09310490945354087, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1914554553357625, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.055301883325903446, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10492560398181668, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.07100240765683008, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.021178353186107095, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04440304278130328, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09031534203467823, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05622091014047323, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.01364098946207377, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.016838422540974916, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.06389487109718507, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.11408691459544405, range: [0, 1]}
  stance_sweep_H: {value: 0.007729680757550398, range: [0, 0.3]}
  stance_sweep_F: {value: 0.008743067351030845, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.9021828139492694, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.17718690095472692, range: [0, 2]}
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
