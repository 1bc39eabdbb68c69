# Made by: felis optimize configs/optimize/walk_stage13.yaml --set generations=9
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage13': CMA-ES, the best candidate evaluated in the whole run.
# cost = 435.04553921903806, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06667000970241643, slow.phase_error = 0.09064794618323946, trot.phase_error = 0.030561555532863882, walk.steady_speed = 0.2047195526953246, slow.steady_speed = 0.14957297994946558, trot.steady_speed = 0.2500504772910921, speed_order[walk>slow] = -0.017753327758492615, speed_order[trot>walk] = 0.005848963578063637, slow.cycle = 1.319999999999606, walk.cycle = 1.15000000000013, trot.cycle = 0.5849999999996758, walk.stride_length = 0.2354274855996499, slow.stride_length = 0.19743633353323564, walk.duty_factor = 0.8413448180050014, slow.duty_factor = 0.8163378716310086, trot.duty_factor = 0.8080022228396777, walk.foot_clearance = 0.012434915695202688, slow.foot_clearance = 0.01325692276741018, trot.foot_clearance = 0.006284675932024008, walk.forward_fraction = 1, slow.forward_fraction = 0.9777777777777777, trot.forward_fraction = 0.9944444444444445, walk.short_liftoffs = 45, slow.short_liftoffs = 29, trot.short_liftoffs = 54
# Generation 9, seed 13, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage13/ by default).
parameters:
  phi_1_H: {value: 10.496825461749307, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 20.339995926758583, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -18.14473219125699, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 6.166044550205622, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 57.55217749552725, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 36.71837706808495, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 23.00129181400391, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 51.30049605019857, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.412181905746512, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.6959203820346054, range: [0, 4]}
  G_BFA_L: {value: 907.3288022047343, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 928.2401073588263, range: [0, 1100]}
  l_off_BFA: {value: 0.0003064068068865653, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.201081574026063, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.6948227322917254, range: [0, 3]}
  C_BFP_s: {value: 0.1098662025688801, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.5184088789247728, range: [0, 1]}
  G_IP_Y: {value: 0.12848765680043708, range: [0, 1]}
  G_BFA_LS: {value: 189.01379388280606, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 125.27385657172614, range: [0, 400]}
  G_VA_Y: {value: 0.3153392723582731, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9258546043310786, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.021831611181333185, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.1577993659159304, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.852323509333629, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 92.24807767731699, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.74225016716104, range: [50, 150]}
  l_off_SF: {value: 0.0002878609213302256, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.6121801346697353, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 113.13846974755064, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.6300590998278092, range: [0, 7]}
  C_EE: {value: 0.9679853818169966, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.8880678242934732, range: [0, 1]}
  C_WF: {value: 0.3176002317097459, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.14698733901468802, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.0918188965389895, range: [0, 1]}
  G_EF_Y: {value: 0.3418167111773395, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2890287504158445, range: [0, 1]}
  G_EF_L: {value: 120.68819269342998, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 408.43822181051536, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.4286303679523398, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.01841846187642347, range: [0, 1]}
  S0_IP: {value: 0.03100563488957348, range: [0, 0.7]}
  S0_BFA: {value: 0.29492014574766223, range: [0, 0.7]}
  S0_BFP: {value: 0.23671920736760618, range: [0, 0.7]}
  S0_VA: {value: 0.3158252451175061, range: [0, 0.7]}
  S0_SF: {value: 0.05391227688447291, range: [0, 0.7]}
  S0_SE: {value: 0.06850119344150235, range: [0, 0.7]}
  S0_EF: {value: 0.33859129812874256, range: [0, 0.7]}
  S0_EE: {value: 0.4195426822441566, range: [0, 0.7]}
  S0_WF: {value: 0.2119220181572358, range: [0, 0.7]}
  S0_WE: {value: 0.02858369982218012, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.23733720672803477, range: [0, 1]}
  G_stance_L: {value: 26.1917358580473, range: [5, 100]}
  G_stance_V: {value: 0.29331692915143076, range: [0, 2]}
  G_stance_Lp: {value: 33.784245949091144, range: [0, 60]}
  G_stance_Vp: {value: 0.5071959990802563, range: [0, 2]}
  G_swing_L: {value: 7.759002178112131, range: [5, 80]}
  G_swing_V: {value: 0.7783410351048896, range: [0, 2]}
  G_tilt_roll: {value: 21.143330958955055, range: [0, 30]}
  G_tilt_pitch: {value: 2.834769762855087, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.2013422049604502, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.047530482775395407, range: [0.03, 1]}
  lambda_IP: {value: -0.0708220642499128, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08355575281244017, range: [0, 0.2]}
  lambda_VA: {value: 0.1340744743478377, range: [0, 0.2]}
  lambda_BFP: {value: -0.10705248502057586, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.12262223948450086, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.026831256508270306, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.25818661619088595, range: [-0.4, 0]}
  lambda_EE: {value: 0.0345341105394811, range: [0, 0.4]}
  lambda_WF: {value: 0.08905370137926646, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.19473204882938558, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06675050055211867, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10354774067437886, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.0687435727355501, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.0183397179020906, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04839836828323153, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.10461176493413969, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.04699495229664697, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.0223215753122219, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.018228575014492692, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07820041682142832, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.13067149437561418, range: [0, 1]}
  stance_sweep_H: {value: 0.005246716496952894, range: [0, 0.3]}
  stance_sweep_F: {value: 0.017343199466302847, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.9893283407181113, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.14891597825261482, range: [0, 2]}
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
