# Made by: felis optimize configs/optimize/walk_stage51.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage51': CMA-ES, the best candidate evaluated in the whole run.
# cost = 9581.93506925477, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.01926896145728718, slow.phase_error = 0.05068119240088753, trot.phase_error = 0.18599172409481146, walk.steady_speed = 0.3188062001540036, slow.steady_speed = 0.23158377565952795, trot.steady_speed = 0.4988762999270774, speed_order[walk>slow] = -0.01774729179661727, speed_order[trot>walk] = -0.10036854973457288, slow.cycle = 0.9950000000003323, walk.cycle = 0.7750000000002587, trot.cycle = 0.4199999999997673, walk.stride_length = 0.24707480511943528, slow.stride_length = 0.23042585678130725, walk.duty_factor = 0.6054459572103362, slow.duty_factor = 0.6176715754376215, trot.duty_factor = 0.5890525145873854, walk.foot_clearance = 0.033257574741093844, slow.foot_clearance = 0.04082820846000296, trot.foot_clearance = 0.025513003620990293, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 25, slow.short_liftoffs = 42, trot.short_liftoffs = 85, trot.swing_duration = 0.1104545454545641
# Generation 24, seed 51, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage51/ by default).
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
  G_IP_F: {value: 0.5387570447170642, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 789.3751159911521, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6424631669181614, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 154.35758197740554, range: [0, 400]}
  G_VA_Y: {value: 0.3851971624564449, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 1.1015348920149837, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 51.18911749997745, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.1301622200221671, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.14502685749107433, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.5017500115770575, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 461.8225721515349, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.24214061030826994, range: [0, 1]}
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
  G_stance_L: {value: 22.125239200076393, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 11.555491195871987, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 10.544348176160103, range: [5, 80]}
  G_swing_V: {value: 0.2689592465950257, range: [0, 2]}
  G_tilt_roll: {value: 26.804681184953154, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.19909691446746758, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.055457506738288205, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07905836719984809, range: [-0.2, 0]}
  lambda_BFA: {value: 0.026348790153320846, range: [0, 0.2]}
  lambda_VA: {value: 0.17415846528704676, range: [0, 0.2]}
  lambda_BFP: {value: -0.12697558405649645, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.18075011722142678, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.05158500161067807, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.34512623133222586, range: [-0.4, 0]}
  lambda_EE: {value: 0.008809448758962848, range: [0, 0.4]}
  lambda_WF: {value: 0.004951365333909656, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.12560827838160193, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.05010807735201889, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07401306271555373, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.02881480991948559, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.04089830055125432, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.006695024195981134, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.029305747304251378, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.01746943617041135, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.02808870047725336, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.007696104369925684, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.14284905391480082, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.10924100487661927, range: [0, 0.3]}
  stance_sweep_F: {value: 0.04733395030626501, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.511513372548619, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6783780604218004, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.09680757264762106, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.20505118229621225, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.1425165495592617, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.22434832690527612, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.11799692599511884, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.034057823596299344, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2709444282950758, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.23921100699123363, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03243643661518429, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.013272405310259326, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.18464021701713978, range: [0, 2]}
  G_RG_VA: {value: 0.10594582663245414, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9373885521508355, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8726985401514215, range: [0, 1]}
  G_RG_BFP: {value: 0.1818422983555037, range: [0, 2]}
  swing_touchdown_airborne_H: {value: 0.06687032086145141, range: [0, 0.15]}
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
