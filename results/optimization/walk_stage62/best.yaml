# Made by: felis optimize configs/optimize/walk_stage62.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage62': CMA-ES, the best candidate evaluated in the whole run.
# cost = 8392.614634295838, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.07035155135618076, slow.phase_error = 0.028266138169260602, trot.phase_error = 0.029684960251641135, walk.steady_speed = 0.30733065696381523, slow.steady_speed = 0.2039185845447274, trot.steady_speed = 0.527289938941928, speed_order[walk>slow] = -0.04223649705566962, speed_order[trot>walk] = -0.14312661773715896, slow.cycle = 0.9299999999994846, walk.cycle = 0.7949999999999724, trot.cycle = 0.4050000000001352, walk.stride_length = 0.24432787228622463, slow.stride_length = 0.18964428362649136, walk.duty_factor = 0.6290636287857738, slow.duty_factor = 0.7307585440400111, trot.duty_factor = 0.6635176437899416, walk.foot_clearance = 0.0222095330011807, slow.foot_clearance = 0.02145694358330448, trot.foot_clearance = 0.019158531827672094, walk.forward_fraction = 1, slow.forward_fraction = 0.9972222222222222, trot.forward_fraction = 1, walk.short_liftoffs = 22, slow.short_liftoffs = 17, trot.short_liftoffs = 2, trot.swing_duration = 0.13738636363637588
# Generation 20, seed 62, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage62/ by default).
parameters:
  phi_1_H: {value: 14.3082908602235, paper: 0.034}
  phi_2_H: {value: 19.318824109984288, paper: 0.23}
  phi_1_F: {value: -14.609750158711373, paper: 3.934}
  phi_2_F: {value: 1.1667286721234875, paper: 0.0143}
  psi_1_H: {value: 57.05251055102951, paper: 13.234}
  psi_2_H: {value: 38.41070599103188, paper: 29.756}
  psi_1_F: {value: 25.491665919467707, paper: 1.32}
  psi_2_F: {value: 50.283971741080094, paper: 32.12}
  G_BFA_F: {value: 1.6065481896902125, paper: 3.455}
  G_IP_F: {value: 0, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 628.0502332195817, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.5547334999905451, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 68.59176569671322, range: [0, 400]}
  G_VA_Y: {value: 0.420983102371286, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.21259871334956343, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 57.6929051689365, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.14630474210241057, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.23479990161718328, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.32561655798302935, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 492.87298397058777, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2753163296994598, range: [0, 1]}
  S0_IP: {value: 0.034130713157972566}
  S0_BFA: {value: 0.3314956855399266}
  S0_BFP: {value: 0.2165820245018542}
  S0_VA: {value: 0.30982207845428644}
  S0_SF: {value: 0.053664339982976046}
  S0_SE: {value: 0.06750127233043964}
  S0_EF: {value: 0.3547373219801422}
  S0_EE: {value: 0.38814176321113153}
  S0_WF: {value: 0.2268416292770766}
  S0_WE: {value: 0.052505148430151166}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.24457149334415285}
  G_stance_L: {value: 19.472810120178746, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 30.783146930560605, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 31.325341614709618, range: [5, 80]}
  G_swing_V: {value: 0.37507395674630734, range: [0, 2]}
  G_tilt_roll: {value: 33.860509364856355, range: [0, 80]}
  G_tilt_pitch: {value: 4.463270277750695, range: [0, 10]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.21118497970690497, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.06259115690466581, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08222342735930609, range: [-0.2, 0]}
  lambda_BFA: {value: 0.01240320927573438, range: [0, 0.2]}
  lambda_VA: {value: 0.1695379185758748, range: [0, 0.2]}
  lambda_BFP: {value: -0.18628494630562042, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.17380255716506607, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.019179953917541535, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.39425225882627996, range: [-0.4, 0]}
  lambda_EE: {value: 0.071138041503898, range: [0, 0.4]}
  lambda_WF: {value: 0.010686480667956126, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.08979130475577174, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.01232862166260135, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10203269252314202, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.06680598742389798, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.005321318178374645, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04698822531220366, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.132287772658177, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.025929761562206288, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.015573535564595963, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.048266314103025044, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07803914633705966, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12013110983565409, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0782607170101323, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.6054309132820204, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.572981485858367, range: [0, 2]}
  swing_reach_onset: {value: 0.6490157628129378, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.20197751939377628, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2542216229517, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.13791541758704448, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.2244992910534451, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.17272098624370041, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.12156538795096113, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: 0.037527266768241696, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1122480961354044, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.08868826375534697, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.015201789678805585, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.37337377951961054, range: [0, 2]}
  G_RG_VA: {value: 0.3121906850530088, range: [0, 1]}
  pf_stance_drive_H: {value: 0.6021468448776839, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8269799018756359, range: [0, 1]}
  G_RG_BFP: {value: 0.5345031856159951, range: [0, 2]}
  G_heave_rate: {value: 1.4098525510246485, range: [0, 10]}
  heave_drive_slope: {value: 9.995955775416803, range: [0, 20]}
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
  swing_landing: all
  va_swing_reflex: silent
  swing_onset_support: hind_pair
