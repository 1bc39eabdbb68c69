# Made by: felis optimize configs/optimize/walk_stage58.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage58': CMA-ES, the best candidate evaluated in the whole run.
# cost = 8309.327978912781, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.061292932504233066, slow.phase_error = 0.05883394496390015, trot.phase_error = 0.02920789018779768, walk.steady_speed = 0.2205429552983319, slow.steady_speed = 0.16138210463701191, trot.steady_speed = 0.5090299615482596, speed_order[walk>slow] = -0.010746219270216406, speed_order[trot>walk] = -0.23335126742534473, slow.cycle = 0.9399999999994791, walk.cycle = 0.7500000000002505, trot.cycle = 0.4100000000005011, walk.stride_length = 0.16540721647380416, slow.stride_length = 0.15169917835870714, walk.duty_factor = 0.8207835509863851, slow.duty_factor = 0.8302306196165602, trot.duty_factor = 0.6712975826618505, walk.foot_clearance = 0.01839286001242481, slow.foot_clearance = 0.022287545552499646, trot.foot_clearance = 0.019501009922053444, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 3, slow.short_liftoffs = 11, trot.short_liftoffs = 3, trot.swing_duration = 0.1374418604651251
# Generation 30, seed 58, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage58/ by default).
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
  G_IP_F: {value: 0.3649916516336711, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 746.3716950360348, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7105500625176452, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 125.7823140932022, range: [0, 400]}
  G_VA_Y: {value: 0.40535878403280184, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.4955890697344059, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 59.29291884795496, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.9323115155313858, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.20002476301857228, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.2587451055122806, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 668.5350930158907, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.20786996769470714, range: [0, 1]}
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
  G_stance_L: {value: 35.697215777530076, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 23.85017271264926, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 27.078628387977734, range: [5, 80]}
  G_swing_V: {value: 0.6088996909699718, range: [0, 2]}
  G_tilt_roll: {value: 34.38527589791043, range: [0, 80]}
  G_tilt_pitch: {value: 3.6703717105873666, range: [0, 10]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1584542721628427, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.06367540393738808, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07652670007720679, range: [-0.2, 0]}
  lambda_BFA: {value: 0.02362542672327638, range: [0, 0.2]}
  lambda_VA: {value: 0.1489314252770773, range: [0, 0.2]}
  lambda_BFP: {value: -0.19193386999500353, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.19183244214065404, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.01578806747433652, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.30701506884895025, range: [-0.4, 0]}
  lambda_EE: {value: 0.11849069949451999, range: [0, 0.4]}
  lambda_WF: {value: -0.013711303983309692, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.15304052080692992, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.07604264205705517, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07530650817717734, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.09980307188317479, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: 0, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.07353882311187886, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09726519659775544, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.035077146599788174, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.03325237371619334, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.02779414142270486, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.09157227960845751, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0712876861984671, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.799369038934994, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.865759600533371, range: [0, 2]}
  swing_reach_onset: {value: 0.6077943400789442, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.1759998024850589, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.09958953467345033, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.019361909932807772, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.27263421987154784, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.28137089089835615, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.13666552939034327, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: 0.24012041846422555, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.12081980968392736, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.07611701492767466, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.011298954662361185, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.3831311348403841, range: [0, 2]}
  G_RG_VA: {value: 0.34485182695024436, range: [0, 1]}
  pf_stance_drive_H: {value: 0.566970036325871, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8173725251689522, range: [0, 1]}
  G_RG_BFP: {value: 0.5133465272786397, range: [0, 2]}
  G_heave_rate: {value: 1.8632988571149505, range: [0, 10]}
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
