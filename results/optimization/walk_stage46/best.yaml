# Made by: felis optimize configs/optimize/walk_stage46.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage46': CMA-ES, the best candidate evaluated in the whole run.
# cost = 4092.6115524087504, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06409847289199977, slow.phase_error = 0.022759631671432246, trot.phase_error = 0.07661050491638677, walk.steady_speed = 0.32275844675277493, slow.steady_speed = 0.2492228796650736, trot.steady_speed = 0.5059852486042483, speed_order[walk>slow] = 0.0012312968118207701, speed_order[trot>walk] = -0.10253719016327967, slow.cycle = 0.9249999999997617, walk.cycle = 0.7599999999995788, trot.cycle = 0.43999999999975614, walk.stride_length = 0.245296419531973, slow.stride_length = 0.23053116369013368, walk.duty_factor = 0.6599055293136983, slow.duty_factor = 0.5943317588218949, trot.duty_factor = 0.6476799110864129, walk.foot_clearance = 0.011545052458325513, slow.foot_clearance = 0.027561328647465404, trot.foot_clearance = 0.012807833024071175, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 22, slow.short_liftoffs = 39, trot.short_liftoffs = 103, trot.swing_duration = 0.11646341463415472
# Generation 30, seed 46, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage46/ by default).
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
  G_IP_F: {value: 0.8400400149710401, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 801.7767100546009, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7224362699213022, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 159.3174847258986, range: [0, 400]}
  G_VA_Y: {value: 0.406086506521461, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7535189014864399, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 54.022870559177456, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.4296429919027846, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.18852402835849108, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.41976272693896577, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 463.0981949269281, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.20958474819993295, range: [0, 1]}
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
  G_stance_L: {value: 22.16795385866046, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 17.620574365905007, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 6.643103983348541, range: [5, 80]}
  G_swing_V: {value: 0.3146114389884418, range: [0, 2]}
  G_tilt_roll: {value: 19.703442381434574, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1947598106977687, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.0586210203712816, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08242259768058728, range: [-0.2, 0]}
  lambda_BFA: {value: 0.039886391458928264, range: [0, 0.2]}
  lambda_VA: {value: 0.15591000749928324, range: [0, 0.2]}
  lambda_BFP: {value: -0.11203300867212024, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.15137691817363771, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.03520044120796071, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3578927210762184, range: [-0.4, 0]}
  lambda_EE: {value: 0.015550491096528918, range: [0, 0.4]}
  lambda_WF: {value: 0.01047873464318435, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1367858936236639, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.05810769743133041, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07712518208216793, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.030638364388285436, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.03513830860321518, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.02228564339464439, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.06313485124905312, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.020960509664194216, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.02234028111214876, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.037238912538878205, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.15, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.11309312883976173, range: [0, 0.3]}
  stance_sweep_F: {value: 0.05690221733306743, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.2033053516161134, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6626821527704546, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.11255642542533636, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.21293322370852377, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.09026430141644365, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.23675847267206637, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.08603534448916723, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.038095885748250895, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2951138602801854, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.2509709197733751, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.02997461232944222, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.007351541302047995, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.04957413570133819, range: [0, 2]}
  G_RG_VA: {value: 0.08653241497881103, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9278538811458642, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9705914048263217, range: [0, 1]}
  G_RG_BFP: {value: 0.22268086819608415, range: [0, 2]}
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
