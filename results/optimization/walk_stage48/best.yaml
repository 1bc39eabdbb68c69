# Made by: felis optimize configs/optimize/walk_stage48.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage48': CMA-ES, the best candidate evaluated in the whole run.
# cost = 4779.814442071028, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06232762667455605, slow.phase_error = 0.013304954675953828, trot.phase_error = 0.0689825098235064, walk.steady_speed = 0.3402966911637914, slow.steady_speed = 0.28579001628977174, trot.steady_speed = 0.5158071166938836, speed_order[walk>slow] = 0.031230330012911867, speed_order[trot>walk] = -0.0904362527391443, slow.cycle = 0.9099999999994958, walk.cycle = 0.7450000000002488, trot.cycle = 0.43999999999975614, walk.stride_length = 0.25352103491710926, slow.stride_length = 0.26006891482354816, walk.duty_factor = 0.5734926368435677, slow.duty_factor = 0.6237843845512643, trot.duty_factor = 0.6051681022506252, walk.foot_clearance = 0.014967531214686396, slow.foot_clearance = 0.03487361177495173, trot.foot_clearance = 0.01694418162465595, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 38, slow.short_liftoffs = 43, trot.short_liftoffs = 86, trot.swing_duration = 0.13426829268293788
# Generation 20, seed 48, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage48/ by default).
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
  G_IP_F: {value: 0.7613236037819849, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 837.4965393152049, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.5235150913122383, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 140.87941806755498, range: [0, 400]}
  G_VA_Y: {value: 0.3514002095194757, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7865340669497036, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 53.56783742212438, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.20902887331964912, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.23673090384134055, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.4441387770523679, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 445.02715284710484, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.27804367592230794, range: [0, 1]}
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
  G_stance_L: {value: 23.100305272744276, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 17.411275494055214, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 9.388379862950986, range: [5, 80]}
  G_swing_V: {value: 0.28664552943808763, range: [0, 2]}
  G_tilt_roll: {value: 27.279277281838624, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.19164472724052214, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05193449701622847, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08061182468517751, range: [-0.2, 0]}
  lambda_BFA: {value: 0.031081230294233635, range: [0, 0.2]}
  lambda_VA: {value: 0.16322452376124466, range: [0, 0.2]}
  lambda_BFP: {value: -0.11410425618802038, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.16826284257663007, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.04813527146436415, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3411467441473675, range: [-0.4, 0]}
  lambda_EE: {value: 0.002932027377386062, range: [0, 0.4]}
  lambda_WF: {value: 0.00029915358614997104, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.14657058383958016, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06097488031146837, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.0865361909298177, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.03199429491429269, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.038181651509850194, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.008451832672525942, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.042526399765189245, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.00928702977542906, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.022417289959003203, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.03157518503640461, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.140741207711674, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.1343330497891853, range: [0, 0.3]}
  stance_sweep_F: {value: 0.06001933396544797, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.9078027372173216, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6647215646660609, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.11308971911149418, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.22907451556025482, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.1042714645263458, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.1965468494973304, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.06986771205976795, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.056965453633414286, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.2541930520648692, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.23966953737626195, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.03782305201249543, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.007982929977561677, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.09465795917002534, range: [0, 2]}
  G_RG_VA: {value: 0.09607817925923061, range: [0, 1]}
  pf_stance_drive_H: {value: 0.8930269839063255, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9580306352808413, range: [0, 1]}
  G_RG_BFP: {value: 0.31558650289990564, range: [0, 2]}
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
