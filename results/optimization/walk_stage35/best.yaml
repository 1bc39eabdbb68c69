# Made by: felis optimize walk_stage35.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage35': CMA-ES, the best candidate evaluated in the whole run.
# cost = 3744.4156689883243, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.03713716647600207, slow.phase_error = 0.04710129400058122, trot.phase_error = 0.062129068075891025, walk.steady_speed = 0.3167601235541907, slow.steady_speed = 0.20062881763619433, trot.steady_speed = 0.34333538128185365, speed_order[walk>slow] = -0.06597410150894778, speed_order[trot>walk] = 0.052614773160884754, slow.cycle = 0.7699999999982055, walk.cycle = 0.8049999999995539, trot.cycle = 0.4900000000005988, walk.stride_length = 0.25499189946098216, slow.stride_length = 0.1544841895795096, walk.duty_factor = 0.6257894736842106, slow.duty_factor = 0.7335526315789473, trot.duty_factor = 0.7539473684210526, walk.foot_clearance = 0.02034997734114067, slow.foot_clearance = 0.010883333899929258, trot.foot_clearance = 0.011365877491811113, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 91, slow.short_liftoffs = 234, trot.short_liftoffs = 75
# Generation 8, seed 35, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage35/ by default).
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
  G_IP_F: {value: 1.2036270537269644, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 850.928003828936, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7975595863014902, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 113.82781964881457, range: [0, 400]}
  G_VA_Y: {value: 0.28552559527266086, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 56.55231210356605, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.0423154706379552, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.13869482773837355, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3248721174462342, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 414.46650130479713, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2234136568626218, range: [0, 1]}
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
  G_stance_L: {value: 17.83269944726005, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 13.741138787079253, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 7.325569127815401, range: [5, 80]}
  G_swing_V: {value: 0.5419351283935382, range: [0, 2]}
  G_tilt_roll: {value: 16.945927832318763, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1774075354039572}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.0767262205150273}
  lambda_IP: {value: -0.07246717592290737, range: [-0.2, 0]}
  lambda_BFA: {value: 0.05751209219186658, range: [0, 0.2]}
  lambda_VA: {value: 0.1415854571892154, range: [0, 0.2]}
  lambda_BFP: {value: -0.13952747899821905, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.11645415285471067, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.02891684520414228, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.35384015264000024, range: [-0.4, 0]}
  lambda_EE: {value: 0.02323939566312558, range: [0, 0.4]}
  lambda_WF: {value: 0.07696651164172268, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.13932580786797552, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.05288156265304266, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07829278778573565, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.0584973833978652, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.01419615040654694, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03661911153673034, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08688173964836249, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.008569694025976758, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.013363432596440355, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.05005328065563202, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.13488468774717374, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.0973118976310691, range: [0, 0.3]}
  stance_sweep_F: {value: 0.029308312530063253, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.920597275924606, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.7003008365479474, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.1188055312147101, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.32230375365624053, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.020575241329836735, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.2563041220296936, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.06647787742278355, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.08609830790258928, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2891768187013627, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.13660997616686732, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03452389951865527, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.012156126296110573, range: [0, 0.15]}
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
