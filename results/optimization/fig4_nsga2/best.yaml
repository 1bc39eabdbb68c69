# Made by: felis optimize configs/optimize/fig4_nsga2.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'fig4_nsga2': NSGA-II, the compromise solution of the final Pareto front,
# the front member closest to the ideal point once the objectives are normalised to [0, 1]
# over the front.
# F1 = 119129.99314714887, F2 = 1278.5000974871487
# Generation 64, seed 4, population 32.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/fig4_nsga2/ by default).
parameters:
  phi_1_H: {value: 20.14426707388961, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 6.031585649936715, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -8.090861496060127, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 7.257616884388597, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 23.451704430904122, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 41.8105282251053, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 13.950405933875773, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 39.78708331465029, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.114571237934537, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 2.3149858544555832, range: [0, 4]}
  G_BFA_L: {value: 807.3913721610351, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 859.6771062260617, range: [0, 1100]}
  l_off_BFA: {value: 0.000363578373659448, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.2194130726140833, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.9290718058958376, range: [0, 3]}
  C_BFP_s: {value: 0.3769538111085576, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.42328114264095323, range: [0, 1]}
  G_IP_Y: {value: 0.14274337971992912, range: [0, 1]}
  G_BFA_LS: {value: 214.25316932101617, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 123.23008098985504, range: [0, 400]}
  G_VA_Y: {value: 0.3274532228133397, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8733448808505834, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.024779504956548275, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.097671484972219, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.5454353098581395, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 117.27471968472844, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 56.37290755761168, range: [50, 150]}
  l_off_SF: {value: 0.00028516488291991716, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 3.0614313341424566, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 157.53111909140068, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.8698972882813839, range: [0, 7]}
  C_EE: {value: 0.9821258923396508, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.8375752350242794, range: [0, 1]}
  C_WF: {value: 0.33572297203194607, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.45794289238526176, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.03964656338785774, range: [0, 1]}
  G_EF_Y: {value: 0.41584275534512755, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.28667499780410616, range: [0, 1]}
  G_EF_L: {value: 90.46524425586938, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 385.17861490855876, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3330997428193351, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.2706504858014417, range: [0, 1]}
  S0_IP: {value: 0.11171851753337338, range: [0, 0.7]}
  S0_BFA: {value: 0.3053980016525964, range: [0, 0.7]}
  S0_BFP: {value: 0.08665759300961084, range: [0, 0.7]}
  S0_VA: {value: 0.3616175491601148, range: [0, 0.7]}
  S0_SF: {value: 0.02995183977458396, range: [0, 0.7]}
  S0_SE: {value: 0.21854599512266656, range: [0, 0.7]}
  S0_EF: {value: 0.25533689483490324, range: [0, 0.7]}
  S0_EE: {value: 0.37793662437631037, range: [0, 0.7]}
  S0_WF: {value: 0.11467812414994978, range: [0, 0.7]}
  S0_WE: {value: 0.06321459710009526, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.09395887648426345, range: [0, 1]}
  G_stance_L: {value: 31.899680839923345, range: [5, 100]}
  G_stance_V: {value: 0.6940189489769154, range: [0, 2]}
  G_stance_Lp: {value: 34.21726889008714, range: [0, 60]}
  G_stance_Vp: {value: 0.6829342889376555, range: [0, 2]}
  G_swing_L: {value: 6.514993168334412, range: [5, 80]}
  G_swing_V: {value: 0.7799730761118641, range: [0, 2]}
  G_tilt_roll: {value: 24.37045454267885, range: [0, 30]}
  G_tilt_pitch: {value: 0.41596087424467154, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.16048753043842734, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  lambda_IP: {value: -0.07297525714178199, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08216513698036552, range: [0, 0.2]}
  lambda_VA: {value: 0.11946295664481654, range: [0, 0.2]}
  lambda_BFP: {value: -0.10980993550122398, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.10566710510358443, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.06705144891289602, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.14063330947085698, range: [-0.4, 0]}
  lambda_EE: {value: 0.05628969725306924, range: [0, 0.4]}
  lambda_WF: {value: 0.07554643022562307, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.16160860324134105, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.028522765577035942, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.1134914350139988, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.09661716082278864, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.02052088269051526, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.022235615394717387, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08812358305154448, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.0545330734641606, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04059025631584075, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07726602317581674, range: [-0.15, 0.15]}
  G_tilt_roll_rate: {value: 1.731838546248266, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.04110423811534114, range: [0, 2]}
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
