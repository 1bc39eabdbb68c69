# Made by: felis optimize configs/optimize/fig4_nsga2.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'fig4_nsga2': NSGA-II, the compromise solution of the final Pareto front,
# the front member closest to the ideal point once the objectives are normalised to [0, 1]
# over the front's members that reach a steady speed of 0.15 m/s in every scenario
# (compromise.min_steady_speed; the whole front if none does).
# F1 = 55958.26025713689, F2 = 2995.133617758025, walk.steady_speed = 0.37832405840008826, slow.steady_speed = 0.2956731753336733, trot.steady_speed = 0.3903292213018653
# Generation 64, seed 4, population 32.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/fig4_nsga2/ by default).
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
  G_IP_F: {value: 1.3603428735376604, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 798.7932973512545, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7554340586128356, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 132.34477332702275, range: [0, 400]}
  G_VA_Y: {value: 0.2666916168710166, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 57.60488040792109, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.9872670054167487, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.21743617335428234, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.2689944260582706, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 433.3825805752746, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.2351250003424597, range: [0, 1]}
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
  G_stance_L: {value: 13.212204810409013, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 14.24318946147256, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 5.143100085558874, range: [5, 80]}
  G_swing_V: {value: 0.6281915651353243, range: [0, 2]}
  G_tilt_roll: {value: 17.133002279531475, range: [0, 80]}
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
  lambda_IP: {value: -0.08228027303618832, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06295263305614386, range: [0, 0.2]}
  lambda_VA: {value: 0.14185881802464803, range: [0, 0.2]}
  lambda_BFP: {value: -0.11983372070300016, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.1132759283264248, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.040655700147003204, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3581571739653162, range: [-0.4, 0]}
  lambda_EE: {value: 0.03883939484133194, range: [0, 0.4]}
  lambda_WF: {value: 0.09053291502369323, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.10358415728556492, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.055087028264661234, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.0611625410162276, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.02283730444944233, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.013704845814244537, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.053975854737323775, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.06969360359888295, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.007498882951985574, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.01196196460750385, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.06812944155962317, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.120023683870293, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.087466983714267, range: [0, 0.3]}
  stance_sweep_F: {value: 0.026244847111363268, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.9215047396978884, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6868709497900467, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.13616972828869855, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.34149333610664856, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.023650476987503576, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.26614114570926506, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.07701467165859731, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.08312898157190775, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.31820576008475704, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1593393249607136, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.024831455116030514, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.012463287906272345, range: [0, 0.15]}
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
