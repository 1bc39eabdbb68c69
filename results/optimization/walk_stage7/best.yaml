# Made by: felis optimize configs/optimize/walk_stage7.yaml --set generations=15
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage7': CMA-ES, the best candidate evaluated in the whole run.
# cost = 415.39053558699317, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06848182106069833, slow.phase_error = 0.13823175618993933, trot.phase_error = 0.15496934098817627, walk.steady_speed = 0.11069479991042341, slow.steady_speed = 0.11345834915615793, trot.steady_speed = 0.24209505997520128, speed_order[walk>slow] = 0.031128136534774004, speed_order[trot>walk] = -0.10372656008717202, slow.cycle = 0.9400000000003139, walk.cycle = 0.9499999999998955, trot.cycle = 0.5549999999996924, walk.stride_length = 0.10516005991489068, slow.stride_length = 0.10665084820682408, walk.duty_factor = 0.8645, slow.duty_factor = 0.8355, trot.duty_factor = 0.7275, walk.foot_clearance = 0.004174489068553625, slow.foot_clearance = 0.0055546591200537265, trot.foot_clearance = 0.005692792230172982, walk.forward_fraction = 0.995, slow.forward_fraction = 0.91, trot.forward_fraction = 0.93, walk.short_liftoffs = 48, slow.short_liftoffs = 30, trot.short_liftoffs = 18
# Generation 15, seed 7, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage7/ by default).
parameters:
  phi_1_H: {value: 23.539114855084506, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 2.6001248219547484, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -6.725188184999008, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 8.701794192591356, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 21.51802463043442, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 36.86752130789399, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 14.499565854448274, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 41.93614605794911, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.137332526248545, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.8290526055104668, range: [0, 4]}
  G_BFA_L: {value: 875.0951174905445, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 863.224368706246, range: [0, 1100]}
  l_off_BFA: {value: 0.000315337339345895, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.0588262359937253, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 1.075913882909617, range: [0, 3]}
  C_BFP_s: {value: 0.23151961204033847, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.46310525009582376, range: [0, 1]}
  G_IP_Y: {value: 0.0744219054376096, range: [0, 1]}
  G_BFA_LS: {value: 203.97371598457792, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 104.96979528388684, range: [0, 400]}
  G_VA_Y: {value: 0.33340309004034696, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9521650046729734, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.018121002417743195, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.0986870701116557, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.215232934448794, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 113.3004982232864, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 55.79050724805704, range: [50, 150]}
  l_off_SF: {value: 0.00023942060459579824, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.509259786851907, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 163.3316474859377, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.61730653868557, range: [0, 7]}
  C_EE: {value: 0.9124414132502559, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.8700788366769207, range: [0, 1]}
  C_WF: {value: 0.316118657435831, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.3463951850855179, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.1025496465117957, range: [0, 1]}
  G_EF_Y: {value: 0.4488764011959609, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.28785445374034363, range: [0, 1]}
  G_EF_L: {value: 95.37269458183935, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 362.4454768356093, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3932627074384543, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.3035815501513538, range: [0, 1]}
  S0_IP: {value: 0.047922974515625785, range: [0, 0.7]}
  S0_BFA: {value: 0.371715209497216, range: [0, 0.7]}
  S0_BFP: {value: 0.2492393520665642, range: [0, 0.7]}
  S0_VA: {value: 0.3148828179524193, range: [0, 0.7]}
  S0_SF: {value: 0, range: [0, 0.7]}
  S0_SE: {value: 0.21547166191591854, range: [0, 0.7]}
  S0_EF: {value: 0.3179079565283923, range: [0, 0.7]}
  S0_EE: {value: 0.360206482982379, range: [0, 0.7]}
  S0_WF: {value: 0.18289925786818895, range: [0, 0.7]}
  S0_WE: {value: 0.04119841724381558, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.14171997191804747, range: [0, 1]}
  G_stance_L: {value: 25.634408921246, range: [5, 100]}
  G_stance_V: {value: 0.8357619815349617, range: [0, 2]}
  G_stance_Lp: {value: 28.261118035143333, range: [0, 60]}
  G_stance_Vp: {value: 0.7110239538536778, range: [0, 2]}
  G_swing_L: {value: 5, range: [5, 80]}
  G_swing_V: {value: 0.605202121574239, range: [0, 2]}
  G_tilt_roll: {value: 21.922621838326364, range: [0, 30]}
  G_tilt_pitch: {value: 2.294161713383092, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.14707689935590895, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.4, range: [0.03, 0.4]}
  lambda_IP: {value: -0.062187476235515654, range: [-0.2, 0]}
  lambda_BFA: {value: 0.1093270260368635, range: [0, 0.2]}
  lambda_VA: {value: 0.12195663200235342, range: [0, 0.2]}
  lambda_BFP: {value: -0.09593712205249855, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.10849235936961325, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.03018932046129528, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.13116693119849793, range: [-0.4, 0]}
  lambda_EE: {value: 0.09045097195770191, range: [0, 0.4]}
  lambda_WF: {value: 0.0723102689878289, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.13306150605027695, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: 0.025144396689735286, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09820375879126624, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.10349804852820688, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.02296672087025839, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.05683716892038647, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09639297212528092, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.06479534080773597, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.018163590382877164, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07877339397722219, range: [-0.15, 0.15]}
  stance_sweep_H: {value: 0.014357032906288179, range: [0, 0.3]}
  stance_sweep_F: {value: 0, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.880649015291132, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.13998101743105223, range: [0, 2]}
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
  forelimb_force_A: own
  ef_swing_drive: excitatory
