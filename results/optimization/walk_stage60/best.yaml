# Made by: felis optimize configs/optimize/walk_stage60.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage60': CMA-ES, the best candidate evaluated in the whole run.
# cost = 6391.576146457, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.11894955064248092, slow.phase_error = 0.08735213164932787, trot.phase_error = 0.035519172223586803, walk.steady_speed = 0.27763920231460326, slow.steady_speed = 0.1929496761773988, trot.steady_speed = 0.48724280365446804, speed_order[walk>slow] = -0.026804623283984808, speed_order[trot>walk] = -0.14019380076121396, slow.cycle = 0.9600000000011734, walk.cycle = 0.7699999999995732, trot.cycle = 0.40499999999977554, walk.stride_length = 0.21378218578212602, slow.stride_length = 0.18523168913052926, walk.duty_factor = 0.6298971936649069, slow.duty_factor = 0.7260350097249236, trot.duty_factor = 0.6457349263684357, walk.foot_clearance = 0.024715470206866718, slow.foot_clearance = 0.018084604331157272, trot.foot_clearance = 0.021934963825320297, walk.forward_fraction = 1, slow.forward_fraction = 0.9833333333333333, trot.forward_fraction = 1, walk.short_liftoffs = 8, slow.short_liftoffs = 12, trot.short_liftoffs = 0, trot.swing_duration = 0.14420454545455696
# Generation 30, seed 60, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage60/ by default).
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
  G_IP_F: {value: 0.21685366053354616, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 536.3506121021124, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.8503903604316636, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 59.29769553991869, range: [0, 400]}
  G_VA_Y: {value: 0.3660851387195261, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.2623059774236441, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 51.97509316688258, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.04778468594623847, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.23112552969974126, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.43712878860952, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 483.0159712123488, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.26083531722236125, range: [0, 1]}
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
  G_stance_L: {value: 23.930012685886016, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 31.86178918675987, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 22.471398656983695, range: [5, 80]}
  G_swing_V: {value: 0.4046549761663808, range: [0, 2]}
  G_tilt_roll: {value: 33.34452444697136, range: [0, 80]}
  G_tilt_pitch: {value: 4.748099826870071, range: [0, 10]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.2125169826928529, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05951881085738588, range: [0.02, 0.15]}
  lambda_IP: {value: -0.06720510751972719, range: [-0.2, 0]}
  lambda_BFA: {value: 0.0013786353158545446, range: [0, 0.2]}
  lambda_VA: {value: 0.18918322194560386, range: [0, 0.2]}
  lambda_BFP: {value: -0.19489568001682692, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.17734530727243245, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.019675037851301504, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.37476324770124025, range: [-0.4, 0]}
  lambda_EE: {value: 0.09709262865594603, range: [0, 0.4]}
  lambda_WF: {value: 0.020802094876936728, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.10042393979545149, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.025248208858469824, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09231382834796534, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.0907905407722191, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.008560049383496833, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04807011449248493, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.11639489867566605, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.0448260623598661, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.011949653924040848, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.03863975986850199, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07868118181970939, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.13100122714212586, range: [0, 0.3]}
  stance_sweep_F: {value: 0.07732594563497613, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.0804053590120795, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.6446792681860241, range: [0, 2]}
  swing_reach_onset: {value: 0.6471590055154169, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.16660909403279028, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.24139443035605573, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.14628078385391918, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.22833486900953337, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.17310093314718195, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.09358502553148298, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: 0.16362563862515406, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.13314440771425415, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.08186277872960948, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.020617281516628765, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.18036263048618792, range: [0, 2]}
  G_RG_VA: {value: 0.34505130463393513, range: [0, 1]}
  pf_stance_drive_H: {value: 0.5586070409991755, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8882847727490653, range: [0, 1]}
  G_RG_BFP: {value: 0.4237147505224973, range: [0, 2]}
  G_heave_rate: {value: 1.7406209730731146, range: [0, 10]}
  heave_drive_slope: {value: 10.238294806150883, range: [0, 20]}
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
