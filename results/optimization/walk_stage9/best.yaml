# Made by: felis optimize configs/optimize/walk_stage9.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage9': CMA-ES, the best candidate evaluated in the whole run.
# cost = 307.2676594562481, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.0424778887372842, slow.phase_error = 0.04734262778248399, trot.phase_error = 0.15027031418494152, walk.steady_speed = 0.1385087140389677, slow.steady_speed = 0.09731983230923259, trot.steady_speed = 0.26338708120713406, speed_order[walk>slow] = -0.016858923652426958, speed_order[trot>walk] = -0.09025118865842444, slow.cycle = 1.2850000000004291, walk.cycle = 1.120000000000374, trot.cycle = 0.5549999999996924, walk.stride_length = 0.15512975972369564, slow.stride_length = 0.12505598451740566, walk.duty_factor = 0.86, slow.duty_factor = 0.9075, trot.duty_factor = 0.77, walk.foot_clearance = 0.0030711634331921467, slow.foot_clearance = 0.0037438247005797246, trot.foot_clearance = 0.005097407821275284, walk.forward_fraction = 0.99, slow.forward_fraction = 0.975, trot.forward_fraction = 1, walk.short_liftoffs = 40, slow.short_liftoffs = 32, trot.short_liftoffs = 13
# Generation 30, seed 9, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage9/ by default).
parameters:
  phi_1_H: {value: 1.2044155736578332, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 21.76533552214836, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -0.584018352162839, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 8.9075916366703, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 43.20304045105037, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 21.357431225859372, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 13.287785069962105, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 41.923898724998686, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.2277910020788998, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 2.291936751477833, range: [0, 4]}
  G_BFA_L: {value: 808.4725352826105, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 857.8901202574011, range: [0, 1100]}
  l_off_BFA: {value: 0.0003424020379158981, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.2128289151290268, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.8043966798701024, range: [0, 3]}
  C_BFP_s: {value: 0.4369028873942046, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.43752743426182883, range: [0, 1]}
  G_IP_Y: {value: 0.06524060856393556, range: [0, 1]}
  G_BFA_LS: {value: 233.16863489093956, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 76.26718729719894, range: [0, 400]}
  G_VA_Y: {value: 0.1691320011149145, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9245153030154138, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.016866106327180334, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.12493012146008287, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.500234381190282, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 121.52849545843306, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 55.84560987515561, range: [50, 150]}
  l_off_SF: {value: 0.00026587881959980257, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.384467951486132, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 145.36329459049858, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.8227410876118281, range: [0, 7]}
  C_EE: {value: 0.9343687942363847, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.6928791829262139, range: [0, 1]}
  C_WF: {value: 0.32256080289150246, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.2966980691645111, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.17493043333280603, range: [0, 1]}
  G_EF_Y: {value: 0.5025796741738346, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.4015047691193259, range: [0, 1]}
  G_EF_L: {value: 88.2746568598508, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 416.7606073458362, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.33018703008230826, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.30199754988632205, range: [0, 1]}
  S0_IP: {value: 0.12221190302430952, range: [0, 0.7]}
  S0_BFA: {value: 0.34746853917543086, range: [0, 0.7]}
  S0_BFP: {value: 0.20138999283030315, range: [0, 0.7]}
  S0_VA: {value: 0.43197209913089724, range: [0, 0.7]}
  S0_SF: {value: 0.0635106354796793, range: [0, 0.7]}
  S0_SE: {value: 0.25950751535680877, range: [0, 0.7]}
  S0_EF: {value: 0.37244214532635905, range: [0, 0.7]}
  S0_EE: {value: 0.2969919597798972, range: [0, 0.7]}
  S0_WF: {value: 0.06932400044610414, range: [0, 0.7]}
  S0_WE: {value: 0.08166542351954982, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.12289062465764385, range: [0, 1]}
  G_stance_L: {value: 36.394794973857614, range: [5, 100]}
  G_stance_V: {value: 0.7110566517613931, range: [0, 2]}
  G_stance_Lp: {value: 28.63364159239679, range: [0, 60]}
  G_stance_Vp: {value: 0.6732646636773695, range: [0, 2]}
  G_swing_L: {value: 5, range: [5, 80]}
  G_swing_V: {value: 0.7545234529060587, range: [0, 2]}
  G_tilt_roll: {value: 27.59434579543028, range: [0, 30]}
  G_tilt_pitch: {value: 0.8888104457429065, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.15720947672002608, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 1, range: [0.03, 1]}
  lambda_IP: {value: -0.0735145227639432, range: [-0.2, 0]}
  lambda_BFA: {value: 0.0692283496234756, range: [0, 0.2]}
  lambda_VA: {value: 0.10830460409002556, range: [0, 0.2]}
  lambda_BFP: {value: -0.09895188432821772, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.07793775680563962, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.06280185651289746, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.13285885182933704, range: [-0.4, 0]}
  lambda_EE: {value: 0.07010987816206908, range: [0, 0.4]}
  lambda_WF: {value: 0.0525501582752297, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.16260214071414242, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.033892391322639034, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.1402648466106964, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.1394381816267368, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.028743045840356987, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.056206944907070074, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09805688068209202, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05830511214707415, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.005173945406496448, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.057795844737697576, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.06163064225086432, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.10437675425810516, range: [0, 1]}
  stance_sweep_H: {value: 0.03297151545787268, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0067044658144329835, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.828496269588414, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.10662985899995181, range: [0, 2]}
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
