# Made by: felis optimize configs/optimize/walk_stage4.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage4': CMA-ES, the best candidate evaluated in the whole run.
# cost = 241.09968012661727, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.04101684617262058, slow.phase_error = 0.08463362576222588, trot.phase_error = 0.05856868627491851, walk.steady_speed = 0.14717936677724236, slow.steady_speed = 0.1498890763553618, trot.steady_speed = 0.3034087699483384, speed_order[walk>slow] = 0.04018197866695988, speed_order[trot>walk] = -0.11943456147678544, slow.cycle = 1.1250000000003757, walk.cycle = 0.9649999999994652, trot.cycle = 0.5750000000000299, walk.stride_length = 0.14202808893996016, slow.stride_length = 0.16862521089983834, walk.duty_factor = 0.8575, slow.duty_factor = 0.775, trot.duty_factor = 0.807, walk.foot_clearance = 0.007721224258835096, slow.foot_clearance = 0.012956428541683291, trot.foot_clearance = 0.004748413041478189, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 40, slow.short_liftoffs = 38, trot.short_liftoffs = 19
# Generation 60, seed 4, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage4/ by default).
parameters:
  phi_1_H: {value: 23.85007734953955, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 2.3097998213460933, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -7.182678534428046, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 7.8339670219306745, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 24.837053353792186, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 38.31692730134769, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 12.85660039725791, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 37.511678136726545, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 0.7720625847027403, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.8259760449149227, range: [0, 4]}
  G_BFA_L: {value: 869.123202140541, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 951.2275935515308, range: [0, 1100]}
  l_off_BFA: {value: 0.0003495670391328018, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.651797461825946, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.8147354947030506, range: [0, 3]}
  C_BFP_s: {value: 0.354391372713291, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.39625965408701963, range: [0, 1]}
  G_IP_Y: {value: 0.10730277388142115, range: [0, 1]}
  G_BFA_LS: {value: 180.41284328304678, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 79.76841620027618, range: [0, 400]}
  G_VA_Y: {value: 0.26247245373625394, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.918542535510008, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.02097266282029379, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.034973079617819806, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.366280560034809, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 113.27264377892277, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 53.490474280951396, range: [50, 150]}
  l_off_SF: {value: 0.00027885703278401723, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.300988720947416, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 138.3813747034696, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.852416265204909, range: [0, 7]}
  C_EE: {value: 0.9575436019742685, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.7922568501134546, range: [0, 1]}
  C_WF: {value: 0.3459913725283752, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.4300756518118427, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.16201530193271443, range: [0, 1]}
  G_EF_Y: {value: 0.49023938822914787, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2281034741596157, range: [0, 1]}
  G_EF_L: {value: 33.427890742686586, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 396.91683522291083, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3405798047319259, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.2701899746227831, range: [0, 1]}
  S0_IP: {value: 0.06922544218524619, range: [0, 0.7]}
  S0_BFA: {value: 0.3313854837155883, range: [0, 0.7]}
  S0_BFP: {value: 0.22600993311263648, range: [0, 0.7]}
  S0_VA: {value: 0.3789355185826356, range: [0, 0.7]}
  S0_SF: {value: 0.02373646524854093, range: [0, 0.7]}
  S0_SE: {value: 0.2194696944963091, range: [0, 0.7]}
  S0_EF: {value: 0.2858621125969754, range: [0, 0.7]}
  S0_EE: {value: 0.39372359923811895, range: [0, 0.7]}
  S0_WF: {value: 0.14750053723494322, range: [0, 0.7]}
  S0_WE: {value: 0.05447768758881726, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.03505869459318611, range: [0, 1]}
  G_stance_L: {value: 29.068789995108936, range: [5, 100]}
  G_stance_V: {value: 0.8792368018663471, range: [0, 2]}
  G_stance_Lp: {value: 27.725023489005704, range: [0, 60]}
  G_stance_Vp: {value: 0.6123661400423821, range: [0, 2]}
  G_swing_L: {value: 8.327981607436762, range: [5, 80]}
  G_swing_V: {value: 0.6909719646151915, range: [0, 2]}
  G_tilt_roll: {value: 26.613339293968046, range: [0, 30]}
  G_tilt_pitch: {value: 2.1119984280186195, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.15829879397886656, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  lambda_IP: {value: -0.07503519115837813, range: [-0.2, 0]}
  lambda_BFA: {value: 0.0770012827134089, range: [0, 0.2]}
  lambda_VA: {value: 0.14607660350642698, range: [0, 0.2]}
  lambda_BFP: {value: -0.10203003917199702, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.07992077789478912, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.04834522451211539, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.15390086875977937, range: [-0.4, 0]}
  lambda_EE: {value: 0.09707434479014088, range: [0, 0.4]}
  lambda_WF: {value: 0.07653863072527703, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1617711114140891, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.03218570720336165, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10187148619574422, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.11658787884036402, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.017679480720878497, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.07265990079111387, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07396746736446917, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.06858053108284023, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04027431675780982, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07149752224564884, range: [-0.15, 0.15]}
  G_tilt_roll_rate: {value: 1.8786943333297375, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.06979423726385903, range: [0, 2]}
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
  ef_swing_drive: excitatory
