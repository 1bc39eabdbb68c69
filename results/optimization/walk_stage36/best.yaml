# Made by: felis optimize walk_stage36.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage36': CMA-ES, the best candidate evaluated in the whole run.
# cost = 5657.189598358239, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.03684011052913183, slow.phase_error = 0.06395819309564682, trot.phase_error = 0.09842755618615051, walk.steady_speed = 0.29488490059587313, slow.steady_speed = 0.17216935643617562, trot.steady_speed = 0.3627659828517129, speed_order[walk>slow] = -0.07967320505065362, speed_order[trot>walk] = 0.005840142893128508, slow.cycle = 0.8149999999999635, walk.cycle = 0.7899999999995622, trot.cycle = 0.48999999999972843, walk.stride_length = 0.23295907147061065, slow.stride_length = 0.14031802549547684, walk.duty_factor = 0.6065789473684211, slow.duty_factor = 0.6734210526315789, trot.duty_factor = 0.7698684210526315, walk.foot_clearance = 0.02073244916043305, slow.foot_clearance = 0.011390176133842222, trot.foot_clearance = 0.014527128805838067, walk.forward_fraction = 1, slow.forward_fraction = 0.975, trot.forward_fraction = 1, walk.short_liftoffs = 60, slow.short_liftoffs = 205, trot.short_liftoffs = 60
# Generation 8, seed 36, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage36/ by default).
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
  G_IP_F: {value: 1.1733759271529707, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 831.5938931967377, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7946030592435506, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 117.60057585497206, range: [0, 400]}
  G_VA_Y: {value: 0.2764182198304009, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 57.31361326030668, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.114902333548541, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.15478451213741898, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3503166892899474, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 436.93324411892934, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2460514709221215, range: [0, 1]}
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
  G_stance_L: {value: 18.208925838750837, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 12.866712998155457, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 8.349799525073685, range: [5, 80]}
  G_swing_V: {value: 0.5455972748641945, range: [0, 2]}
  G_tilt_roll: {value: 15.975227959780538, range: [0, 80]}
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
  lambda_IP: {value: -0.06734736277248886, range: [-0.2, 0]}
  lambda_BFA: {value: 0.05800589832893815, range: [0, 0.2]}
  lambda_VA: {value: 0.14522910813425316, range: [0, 0.2]}
  lambda_BFP: {value: -0.14211067437645838, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.11964754869121236, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.030711922750475268, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.359683267746287, range: [-0.4, 0]}
  lambda_EE: {value: 0.03296836150654943, range: [0, 0.4]}
  lambda_WF: {value: 0.07125670206833322, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.14443495744040227, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.050377700570367466, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07131983121100524, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.06340641580089401, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.00877001948106961, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03492146184351243, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08310336096738212, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.005740935695645707, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.011929099430858374, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04980345693640257, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.12557743623239062, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.10148110223362802, range: [0, 0.3]}
  stance_sweep_F: {value: 0.02926245599214647, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.043603404030791, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.7117568787441482, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.11656117818985609, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.32383413325492033, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.006572010569124945, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.2649345811979009, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.06602190198652617, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.10446854531044701, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.27479822079720206, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1421434036610682, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03790232012646101, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.00833580788241102, range: [0, 0.15]}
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
