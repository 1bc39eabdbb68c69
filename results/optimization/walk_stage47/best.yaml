# Made by: felis optimize configs/optimize/walk_stage47.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage47': CMA-ES, the best candidate evaluated in the whole run.
# cost = 5121.829894089059, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.039722045643936554, slow.phase_error = 0.024992737759676475, trot.phase_error = 0.0832621807254249, walk.steady_speed = 0.31030437904187474, slow.steady_speed = 0.2479687466832813, trot.steady_speed = 0.5042944766211865, speed_order[walk>slow] = 0.012054991646390956, speed_order[trot>walk] = -0.11641400281884312, slow.cycle = 0.9299999999996711, walk.cycle = 0.7649999999999757, trot.cycle = 0.43999999999975614, walk.stride_length = 0.23738284996702663, slow.stride_length = 0.23061093441537006, walk.duty_factor = 0.5837732703528759, slow.duty_factor = 0.6282300639066407, trot.duty_factor = 0.6362878577382606, walk.foot_clearance = 0.019919050138641432, slow.foot_clearance = 0.02470440000730572, trot.foot_clearance = 0.015424086867110668, walk.forward_fraction = 1, slow.forward_fraction = 0.9944444444444445, trot.forward_fraction = 1, walk.short_liftoffs = 27, slow.short_liftoffs = 50, trot.short_liftoffs = 87, trot.swing_duration = 0.1270731707317241
# Generation 24, seed 47, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage47/ by default).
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
  G_IP_F: {value: 0.7844063745055767, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 828.6973010617738, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6554857647041703, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 154.8521772222619, range: [0, 400]}
  G_VA_Y: {value: 0.3459208203873238, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7946339041303631, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 51.481081278957824, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.3664970546627113, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.19473341793088667, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.44339057820917793, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 444.65928819027016, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.25001568674564867, range: [0, 1]}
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
  G_stance_L: {value: 21.76657653185383, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 17.77223273736255, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 7.726540747755276, range: [5, 80]}
  G_swing_V: {value: 0.2755334781972639, range: [0, 2]}
  G_tilt_roll: {value: 24.268891852862705, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.20144805086551879, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05339585315371287, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08046439818388151, range: [-0.2, 0]}
  lambda_BFA: {value: 0.04759361767176368, range: [0, 0.2]}
  lambda_VA: {value: 0.1613349177630835, range: [0, 0.2]}
  lambda_BFP: {value: -0.1080437583204533, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.16555421773571943, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.04124685962021933, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3460215862149233, range: [-0.4, 0]}
  lambda_EE: {value: 0.00844935095125035, range: [0, 0.4]}
  lambda_WF: {value: -0.00551291720849731, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1457952448568257, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06333944730787548, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08283835700233133, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.03763318251855249, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.03884023966804258, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.010332218179897983, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.055626732820162804, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.021617027906580502, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.019027436405166843, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.03316004892892693, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.14254553090768746, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.1355479573359725, range: [0, 0.3]}
  stance_sweep_F: {value: 0.05481156111324841, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.9521742885468476, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6547684048744543, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.11506778198752876, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2424689320157775, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.10516114359775351, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.22757355756364353, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.08035874864699237, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.05681690208357117, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2740420060706029, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.23892183843287998, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03781261969832827, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.009364096839429271, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.05183577478537603, range: [0, 2]}
  G_RG_VA: {value: 0.0739977533601463, range: [0, 1]}
  pf_stance_drive_H: {value: 0.906981504542079, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9792949936021262, range: [0, 1]}
  G_RG_BFP: {value: 0.2575913328736236, range: [0, 2]}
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
