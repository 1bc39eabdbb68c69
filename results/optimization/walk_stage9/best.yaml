# Made by: felis optimize configs/optimize/walk_stage9.yaml --set generations=60
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage9': CMA-ES, the best candidate evaluated in the whole run.
# cost = 279.8229004026673, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.03208550104941932, slow.phase_error = 0.04483032897293515, trot.phase_error = 0.13352529429070653, walk.steady_speed = 0.14130415723641354, slow.steady_speed = 0.0895263025974902, trot.steady_speed = 0.2805530171009575, speed_order[walk>slow] = -0.0293962789895508, speed_order[trot>walk] = -0.10392282055544055, slow.cycle = 1.3550000000004525, walk.cycle = 1.1100000000001975, trot.cycle = 0.5399999999997007, walk.stride_length = 0.15684761453244694, slow.stride_length = 0.12130814001963973, walk.duty_factor = 0.8225, slow.duty_factor = 0.8945, trot.duty_factor = 0.7655, walk.foot_clearance = 0.0044677669770048145, slow.foot_clearance = 0.004173758760332535, trot.foot_clearance = 0.006107741286846782, walk.forward_fraction = 1, slow.forward_fraction = 0.93, trot.forward_fraction = 1, walk.short_liftoffs = 35, slow.short_liftoffs = 27, trot.short_liftoffs = 16
# Generation 60, seed 9, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage9/ by default).
parameters:
  phi_1_H: {value: -3.417771461760595, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 24.15347606545039, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -1.318857005411361, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 5.287717868392894, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 43.20360842003882, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 23.005159048588755, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 14.855695814063317, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 46.73851769709461, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.33077429340849, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 2.184436861687792, range: [0, 4]}
  G_BFA_L: {value: 706.4169582314969, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 867.8388585336686, range: [0, 1100]}
  l_off_BFA: {value: 0.00035445711052577806, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.78664821566483, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.7404174565863246, range: [0, 3]}
  C_BFP_s: {value: 0.3911303657027164, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.3978636640744239, range: [0, 1]}
  G_IP_Y: {value: 0.013051990752015179, range: [0, 1]}
  G_BFA_LS: {value: 231.71674448874606, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 74.85822124528863, range: [0, 400]}
  G_VA_Y: {value: 0.16190733423629924, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9099163114256206, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.021025107145611416, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.1941399646745826, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.842321142324656, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 123.49839847054461, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 55.89256460743176, range: [50, 150]}
  l_off_SF: {value: 0.000255216009364622, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.74302190721523, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 146.3177226012257, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.3273762767436497, range: [0, 7]}
  C_EE: {value: 0.9604186233686252, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.7055577361942386, range: [0, 1]}
  C_WF: {value: 0.3282072783431492, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.3236092081819576, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.1303104194266499, range: [0, 1]}
  G_EF_Y: {value: 0.46170667475024973, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.4114205358642808, range: [0, 1]}
  G_EF_L: {value: 58.66893663821242, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 421.8053309013609, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3673083184360996, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.14507868988722206, range: [0, 1]}
  S0_IP: {value: 0.14605827026076054, range: [0, 0.7]}
  S0_BFA: {value: 0.3532969256006703, range: [0, 0.7]}
  S0_BFP: {value: 0.1330249545355553, range: [0, 0.7]}
  S0_VA: {value: 0.36882700992945583, range: [0, 0.7]}
  S0_SF: {value: 0.08272271910515237, range: [0, 0.7]}
  S0_SE: {value: 0.2541124043202296, range: [0, 0.7]}
  S0_EF: {value: 0.33029601412403015, range: [0, 0.7]}
  S0_EE: {value: 0.3308084345867802, range: [0, 0.7]}
  S0_WF: {value: 0.10458382358347887, range: [0, 0.7]}
  S0_WE: {value: 0.07770744267983076, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.12883933237514267, range: [0, 1]}
  G_stance_L: {value: 33.615972591483725, range: [5, 100]}
  G_stance_V: {value: 0.6739451263920373, range: [0, 2]}
  G_stance_Lp: {value: 27.37493298506923, range: [0, 60]}
  G_stance_Vp: {value: 0.5705848544093224, range: [0, 2]}
  G_swing_L: {value: 5, range: [5, 80]}
  G_swing_V: {value: 0.7350116115551962, range: [0, 2]}
  G_tilt_roll: {value: 25.413885973520532, range: [0, 30]}
  G_tilt_pitch: {value: 1.0882903852082453, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.16217150140602346, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.9592222995467544, range: [0.03, 1]}
  lambda_IP: {value: -0.06797394512870872, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06489316687414905, range: [0, 0.2]}
  lambda_VA: {value: 0.09170789232621367, range: [0, 0.2]}
  lambda_BFP: {value: -0.10323458014037802, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.08118841251112996, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.06947024542988649, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.15004015591343306, range: [-0.4, 0]}
  lambda_EE: {value: 0.069695792412685, range: [0, 0.4]}
  lambda_WF: {value: 0.05594926455509938, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.14704062844286103, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.058200120777807285, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.12852907068571923, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.13380365555471002, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.0241356982149923, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04821708842909243, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07730241422486749, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.07239858472631808, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.013943661658059166, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.05748961657951961, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.0668587137221325, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.06343401962725087, range: [0, 1]}
  stance_sweep_H: {value: 0.04171107661631111, range: [0, 0.3]}
  stance_sweep_F: {value: 0.012872896426672314, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.8275920143279345, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.09105323546719872, range: [0, 2]}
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
