# Made by: felis optimize configs/optimize/walk_stage52.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage52': CMA-ES, the best candidate evaluated in the whole run.
# cost = 8989.032662650543, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.04125374194448661, slow.phase_error = 0.07157680783313003, trot.phase_error = 0.18112957208180536, walk.steady_speed = 0.320426644212559, slow.steady_speed = 0.2253536102152497, trot.steady_speed = 0.5304713207623076, speed_order[walk>slow] = -0.02746695093273438, speed_order[trot>walk] = -0.12993801549660888, slow.cycle = 1.0050000000000492, walk.cycle = 0.7899999999996332, trot.cycle = 0.42999999999977945, walk.stride_length = 0.2531370489278041, slow.stride_length = 0.22648037826633702, walk.duty_factor = 0.6090580716865797, slow.duty_factor = 0.6474020561267019, trot.duty_factor = 0.5301472631286468, walk.foot_clearance = 0.03081415765423091, slow.foot_clearance = 0.02795523977561273, trot.foot_clearance = 0.024082256340972122, walk.forward_fraction = 1, slow.forward_fraction = 0.9916666666666667, trot.forward_fraction = 1, walk.short_liftoffs = 30, slow.short_liftoffs = 30, trot.short_liftoffs = 95, trot.swing_duration = 0.1303571428571522
# Generation 20, seed 52, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage52/ by default).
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
  G_IP_F: {value: 0.6190390809402454, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 802.1709835139665, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6629957524289191, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 151.36314854877742, range: [0, 400]}
  G_VA_Y: {value: 0.4195019228097051, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 1.0274966297989583, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 50.76039664757027, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.10607579983578051, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.49955417989797507, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 452.62673425103515, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2681982244443625, range: [0, 1]}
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
  G_stance_L: {value: 20.593358271479694, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 12.556710064877644, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 11.568183545502745, range: [5, 80]}
  G_swing_V: {value: 0.33560598417967524, range: [0, 2]}
  G_tilt_roll: {value: 28.958784586356145, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1925888767187099, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05716535231637314, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08598119539244818, range: [-0.2, 0]}
  lambda_BFA: {value: 0.030183265206210657, range: [0, 0.2]}
  lambda_VA: {value: 0.18711805949066174, range: [0, 0.2]}
  lambda_BFP: {value: -0.12699069650589057, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.18044208090354633, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.055248384123502706, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3366208859902841, range: [-0.4, 0]}
  lambda_EE: {value: 0, range: [0, 0.4]}
  lambda_WF: {value: -0.002143469118866437, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1377523598800574, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06253780463329307, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07277736371115062, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.03131204069873351, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.039217854969790585, range: [-0.15, 0]}
  lambda_stance_SF: {value: -0.00502490768650435, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.03268692189129569, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.019096146599746122, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.028060802543238787, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.01215011700338577, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.1421634198835157, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.11039264873056687, range: [0, 0.3]}
  stance_sweep_F: {value: 0.04056268808468767, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.334207345357805, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6704465606653862, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.07020567622817202, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.18224729638157985, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.12506979271043786, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.23334721885663287, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.14469609601835148, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.025406991737954143, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2913131337831709, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.2391715374476358, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03321399704409749, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.014792635035229353, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.1573927443674466, range: [0, 2]}
  G_RG_VA: {value: 0.10177825749319855, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9349550453652745, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8315632661901993, range: [0, 1]}
  G_RG_BFP: {value: 0.19139276885853043, range: [0, 2]}
  swing_touchdown_airborne_H: {value: 0.0642968780361167, range: [0, 0.15]}
  swing_touchdown_airborne_F: {value: 0, range: [0, 0.15]}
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
