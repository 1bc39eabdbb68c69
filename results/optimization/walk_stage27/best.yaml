# Made by: felis optimize configs/optimize/walk_stage27.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage27': CMA-ES, the best candidate evaluated in the whole run.
# cost = 697.2521761494203, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.023680257868308574, slow.phase_error = 0.09683541295591758, trot.phase_error = 0.14207021270700348, walk.steady_speed = 0.36653696819343423, slow.steady_speed = 0.24917463722590397, trot.steady_speed = 0.4679863976828258, speed_order[walk>slow] = -0.05506867166105428, speed_order[trot>walk] = -0.009815187441032991, slow.cycle = 0.9950000000001946, walk.cycle = 0.8150000000002721, trot.cycle = 0.48999999999972843, walk.stride_length = 0.29872762907774864, slow.stride_length = 0.24792876403982295, walk.duty_factor = 0.6146151708808002, slow.duty_factor = 0.6818560711308697, trot.duty_factor = 0.6157265907196443, walk.foot_clearance = 0.014924368421887817, slow.foot_clearance = 0.01158883561566618, trot.foot_clearance = 0.01570498323433395, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 70, slow.short_liftoffs = 75, trot.short_liftoffs = 87
# Generation 12, seed 27, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage27/ by default).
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
  G_IP_F: {value: 1.444318369519608, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 923.7914543241927, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6539863157898296, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 99.77638059063496, range: [0, 400]}
  G_VA_Y: {value: 0.2666916168710166, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 50, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.4381472664541577, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.1352922443288256, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.41060896063378366, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 399.2369362102768, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.19986492714166443, range: [0, 1]}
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
  G_stance_L: {value: 17.999670833908684, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 14.646168517724455, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 6.323370414653969, range: [5, 80]}
  G_swing_V: {value: 0.5873218385137877, range: [0, 2]}
  G_tilt_roll: {value: 20.76411419551292, range: [0, 80]}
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
  lambda_IP: {value: -0.07113387150305042, range: [-0.2, 0]}
  lambda_BFA: {value: 0.0717105881879378, range: [0, 0.2]}
  lambda_VA: {value: 0.1412231436742276, range: [0, 0.2]}
  lambda_BFP: {value: -0.1505278166916744, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.12859497114850094, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.02276901216964097, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.34428034923615464, range: [-0.4, 0]}
  lambda_EE: {value: 0.018503656897653112, range: [0, 0.4]}
  lambda_WF: {value: 0.12052643648622065, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1638041919756974, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.0552170511212187, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.070185007005797, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05603078676784114, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.015596552180005002, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.05842003351906658, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.0748045226028341, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.018656364937137404, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.001329270619315097, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.06277425189336415, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.11967168727620342, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.07556395909167, range: [0, 0.3]}
  stance_sweep_F: {value: 0.034220566014912406, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.210394297845524, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6195358053240309, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.09877279486426291, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.31523814871691147, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.028008887346137486, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.21257052104511673, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.03166664682070569, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.09439710161636203, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2943312265759171, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.12306932579683277, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.045721526549570825, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.00988961532226925, range: [0, 0.15]}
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
