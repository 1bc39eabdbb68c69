# Made by: felis optimize configs/optimize/walk_stage49.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage49': CMA-ES, the best candidate evaluated in the whole run.
# cost = 4914.493005366288, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.025787015342200625, slow.phase_error = 0.06064162458025746, trot.phase_error = 0.0683760472107483, walk.steady_speed = 0.3281310610226172, slow.steady_speed = 0.2437792019466467, trot.steady_speed = 0.5022499107447208, speed_order[walk>slow] = -0.01121809849197647, speed_order[trot>walk] = -0.09208608446644934, slow.cycle = 0.9249999999998981, walk.cycle = 0.7399999999995899, trot.cycle = 0.4300000000001436, walk.stride_length = 0.24281698515660213, slow.stride_length = 0.22549576180062336, walk.duty_factor = 0.6079466518477354, slow.duty_factor = 0.603223117532648, trot.duty_factor = 0.5876632397888303, walk.foot_clearance = 0.020680063015130607, slow.foot_clearance = 0.025319848824028053, trot.foot_clearance = 0.018571474171506386, walk.forward_fraction = 1, slow.forward_fraction = 0.9888888888888889, trot.forward_fraction = 1, walk.short_liftoffs = 36, slow.short_liftoffs = 44, trot.short_liftoffs = 84, trot.swing_duration = 0.13658536585367018
# Generation 20, seed 49, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage49/ by default).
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
  G_IP_F: {value: 0.7727879298310867, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 784.4216125968715, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6671047904385529, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 153.41351122740932, range: [0, 400]}
  G_VA_Y: {value: 0.3505360981245264, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8959546745668685, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 51.43893323235385, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.25842001859891794, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.22521515196100564, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.44336016561359937, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 447.176352865852, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.24753339758758444, range: [0, 1]}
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
  G_stance_L: {value: 21.55450048957046, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 16.220277333674552, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 12.2897424272247, range: [5, 80]}
  G_swing_V: {value: 0.263122704806486, range: [0, 2]}
  G_tilt_roll: {value: 23.37794594051537, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.20038073957914532, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05371358512753382, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07745257221457943, range: [-0.2, 0]}
  lambda_BFA: {value: 0.027570888595793187, range: [0, 0.2]}
  lambda_VA: {value: 0.16647115863495976, range: [0, 0.2]}
  lambda_BFP: {value: -0.11697186229645987, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.17146618368556188, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.054546937817327175, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.35257731379027457, range: [-0.4, 0]}
  lambda_EE: {value: 0.0026135861213929515, range: [0, 0.4]}
  lambda_WF: {value: 0.003024444090060631, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.14115213153045067, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.05113640034475374, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08908014286237802, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.0285883567191234, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.03643204008844411, range: [-0.15, 0]}
  lambda_stance_SF: {value: -4.0727272480514665e-05, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.039059271946123506, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.012106815937798072, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.021508649616966923, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.033647011026307454, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.13981717681922484, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12713699193942773, range: [0, 0.3]}
  stance_sweep_F: {value: 0.05214316027562802, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.754577970288004, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6607920853861255, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.1007838856252427, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2025583484580975, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.09399487879038791, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.19187520412773973, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.06715857913140873, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.055271756090357706, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.23309043688305414, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.24330148922005862, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.036366545467470084, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.010701066168435986, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.10657646657137347, range: [0, 2]}
  G_RG_VA: {value: 0.1070708340898016, range: [0, 1]}
  pf_stance_drive_H: {value: 0.879634672290122, range: [0, 1]}
  pf_stance_drive_F: {value: 0.922280451519239, range: [0, 1]}
  G_RG_BFP: {value: 0.27381591393142773, range: [0, 2]}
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
