# Made by: felis optimize configs/optimize/walk_stage14.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage14': CMA-ES, the best candidate evaluated in the whole run.
# cost = 683.7155897318194, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.08694785909910874, slow.phase_error = 0.059115539267151296, trot.phase_error = 0.06134453969269271, walk.steady_speed = 0.18395379405171583, slow.steady_speed = 0.15257649989890398, trot.steady_speed = 0.20333086294845004, speed_order[walk>slow] = 0.006766830821914149, speed_order[trot>walk] = 0.026611379616194752, slow.cycle = 1.2800000000009693, walk.cycle = 1.125000000001375, trot.cycle = 0.589999999999673, walk.stride_length = 0.20694801830843323, slow.stride_length = 0.195297919870745, walk.duty_factor = 0.8466240622395109, slow.duty_factor = 0.8105029174770769, trot.duty_factor = 0.774659627674354, walk.foot_clearance = 0.00857282455688422, slow.foot_clearance = 0.012473749406871286, trot.foot_clearance = 0.007880576077589338, walk.forward_fraction = 1, slow.forward_fraction = 0.9972222222222222, trot.forward_fraction = 1, walk.short_liftoffs = 39, slow.short_liftoffs = 28, trot.short_liftoffs = 39
# Generation 20, seed 14, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage14/ by default).
parameters:
  phi_1_H: {value: 13.538370709115334, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 19.599019945758492, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -14.68399083196876, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 1.3896393384038594, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 57.64222866356014, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 37.816887637406865, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 25.05950653003322, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 51.60032397959997, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.577012908144335, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.798296085976756, range: [0, 4]}
  G_BFA_L: {value: 924.2276252391381, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 895.5235402064726, range: [0, 1100]}
  l_off_BFA: {value: 0.0003139479651795689, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.4452161281208524, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.8233022366801723, range: [0, 3]}
  C_BFP_s: {value: 0.12951433777965962, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.5243279922657048, range: [0, 1]}
  G_IP_Y: {value: 0.1601538529966883, range: [0, 1]}
  G_BFA_LS: {value: 198.93912122607227, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 107.01271936613257, range: [0, 400]}
  G_VA_Y: {value: 0.2698171115937321, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8844880277380565, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.015855621011027745, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.14357882898339377, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.111454392782752, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 94.047975362066, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 52.24465193396304, range: [50, 150]}
  l_off_SF: {value: 0.0002901225921890606, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.7474060929611586, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 115.27396626017693, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.7375884004609861, range: [0, 7]}
  C_EE: {value: 0.8884544195175158, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.9024136822390854, range: [0, 1]}
  C_WF: {value: 0.31515941787996443, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.12084463950205912, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.06656116518837231, range: [0, 1]}
  G_EF_Y: {value: 0.34019851096300446, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2320334241959211, range: [0, 1]}
  G_EF_L: {value: 144.9004569484446, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 436.3467317292481, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.39607504760646356, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.024053809877549896, range: [0, 1]}
  S0_IP: {value: 0.02968349296206168, range: [0, 0.7]}
  S0_BFA: {value: 0.3118734358992163, range: [0, 0.7]}
  S0_BFP: {value: 0.2085907576905082, range: [0, 0.7]}
  S0_VA: {value: 0.30437391073714365, range: [0, 0.7]}
  S0_SF: {value: 0.05451372600745855, range: [0, 0.7]}
  S0_SE: {value: 0.0679533892053906, range: [0, 0.7]}
  S0_EF: {value: 0.35751043668944354, range: [0, 0.7]}
  S0_EE: {value: 0.4080632180752838, range: [0, 0.7]}
  S0_WF: {value: 0.22662751634644884, range: [0, 0.7]}
  S0_WE: {value: 0.052429805072709904, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.255181442898354, range: [0, 1]}
  G_stance_L: {value: 32.02770537433278, range: [5, 100]}
  G_stance_V: {value: 0.36446216119214253, range: [0, 2]}
  G_stance_Lp: {value: 34.08304059921082, range: [0, 60]}
  G_stance_Vp: {value: 0.36270975913950965, range: [0, 2]}
  G_swing_L: {value: 6.119531425738535, range: [5, 80]}
  G_swing_V: {value: 0.7402203085783852, range: [0, 2]}
  G_tilt_roll: {value: 21.690362677951565, range: [0, 30]}
  G_tilt_pitch: {value: 3.0652114752264192, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.18362157095854362, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.07046518556030527, range: [0.03, 1]}
  lambda_IP: {value: -0.07566261215982836, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08849731078038256, range: [0, 0.2]}
  lambda_VA: {value: 0.13168045165603628, range: [0, 0.2]}
  lambda_BFP: {value: -0.1257839613423082, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.12534982243593862, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.023751780682490727, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.2662202725949259, range: [-0.4, 0]}
  lambda_EE: {value: 0.0392716101984495, range: [0, 0.4]}
  lambda_WF: {value: 0.0814516175791226, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.19524119793400918, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.0675595688634335, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10027235301811162, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05716687827814312, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.019121730746565833, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.042777873706073756, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08992923018448667, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.03732860063409844, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.029030926541418065, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.017188829680852995, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.08059725326090629, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.16827113435359137, range: [0, 1]}
  stance_sweep_H: {value: 0.021016632985375944, range: [0, 0.3]}
  stance_sweep_F: {value: 0.006062048507422031, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.9461871148463827, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.0921138332293553, range: [0, 2]}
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
