# Made by: felis optimize configs/optimize/walk_stage50.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage50': CMA-ES, the best candidate evaluated in the whole run.
# cost = 13743.120418869743, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.010200878501170685, slow.phase_error = 0.027184595831238, trot.phase_error = 0.25488523911208627, walk.steady_speed = 0.27760614833928515, slow.steady_speed = 0.23054381453611394, trot.steady_speed = 0.515859807706815, speed_order[walk>slow] = 0.022100810557662998, speed_order[trot>walk] = -0.16885212228270863, slow.cycle = 0.9649999999994652, walk.cycle = 0.7599999999995788, trot.cycle = 0.40499999999977554, walk.stride_length = 0.2109806727377398, slow.stride_length = 0.22247478102722665, walk.duty_factor = 0.5982217282578494, slow.duty_factor = 0.6132258960822451, trot.duty_factor = 0.6160044456793554, walk.foot_clearance = 0.033887199527742, slow.foot_clearance = 0.039659788136016165, trot.foot_clearance = 0.026956275407404424, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 17, slow.short_liftoffs = 15, trot.short_liftoffs = 92, trot.swing_duration = 0.09470588235293662
# Generation 24, seed 50, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage50/ by default).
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
  G_IP_F: {value: 0.6224113020148219, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 828.3589608196621, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.5884414632346561, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 155.58865852980608, range: [0, 400]}
  G_VA_Y: {value: 0.36025688010190143, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9363890710683433, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 51.23003868543924, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.16855582328699645, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.45580845458584907, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 476.45611582651463, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2608687874043444, range: [0, 1]}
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
  G_stance_L: {value: 18.517951461015112, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 12.898791944627188, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 11.284902513376354, range: [5, 80]}
  G_swing_V: {value: 0.2953641854577438, range: [0, 2]}
  G_tilt_roll: {value: 22.429404112084157, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.20181813462632783, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.051377475119884164, range: [0.02, 0.15]}
  lambda_IP: {value: -0.06938646972506596, range: [-0.2, 0]}
  lambda_BFA: {value: 0.03198104217303595, range: [0, 0.2]}
  lambda_VA: {value: 0.16650904871047353, range: [0, 0.2]}
  lambda_BFP: {value: -0.11651532428558734, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.1689055861746281, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.048831562701077205, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.35038022639208566, range: [-0.4, 0]}
  lambda_EE: {value: 0.006079394353738197, range: [0, 0.4]}
  lambda_WF: {value: 0.014181623255797738, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.13792585117907336, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.04838044462428854, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08344327936249642, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.04382612099705921, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.0393079425949143, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.0005433319882212078, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.03265581041351399, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.01549714188690455, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.021556045279420576, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.023904560416942965, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.1398946899469543, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.11852734617096398, range: [0, 0.3]}
  stance_sweep_F: {value: 0.046454741795020155, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.9567669024857413, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6851985935070403, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.08759583852084887, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.21671245268388153, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.09456583278146227, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.18821420116122212, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.10168872297568002, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.03484823955510219, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.24815197734533487, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.24038361213396034, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03516221763777808, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.01611897546229025, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.14116028938531083, range: [0, 2]}
  G_RG_VA: {value: 0.08177104969490362, range: [0, 1]}
  pf_stance_drive_H: {value: 0.8962164265130697, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8745617914477557, range: [0, 1]}
  G_RG_BFP: {value: 0.18796945832599166, range: [0, 2]}
  swing_touchdown_airborne_H: {value: 0.0617430529169459, range: [0, 0.15]}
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
