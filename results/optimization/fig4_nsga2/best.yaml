# Made by: felis optimize configs/optimize/fig4_nsga2.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'fig4_nsga2': NSGA-II, the compromise solution of the final Pareto front,
# the front member closest to the ideal point once the objectives are normalised to [0, 1]
# over the front.
# F1 = 126776.27759512732, F2 = 1839.3509355533752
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
  G_IP_F: {value: 1.6512296233734887, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 745.633072733694, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.8188672933097615, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 69.28817300576232, range: [0, 400]}
  G_VA_Y: {value: 0.2666916168710166, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 61.5028514758561, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.101810792989607, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.19563576825491857, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.32217515584736256, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 394.39527475323075, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.1999787485104592, range: [0, 1]}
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
  G_stance_L: {value: 10.624028149011352, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 14.89261600140498, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 5.218588952208672, range: [5, 80]}
  G_swing_V: {value: 0.8531913594366689, range: [0, 2]}
  G_tilt_roll: {value: 19.95371570040427, range: [0, 80]}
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
  lambda_IP: {value: -0.0847711552091578, range: [-0.2, 0]}
  lambda_BFA: {value: 0.04707021029385154, range: [0, 0.2]}
  lambda_VA: {value: 0.15262169786436705, range: [0, 0.2]}
  lambda_BFP: {value: -0.15679454431214002, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.11253310974550196, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.04644336793738845, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.37342719924383566, range: [-0.4, 0]}
  lambda_EE: {value: 0.03431049600226227, range: [0, 0.4]}
  lambda_WF: {value: 0.07377586589177079, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.15745734392454666, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.09547617386646103, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.02630375320895041, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.017798164955169095, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.018420163432028392, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03860169362215759, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08105055650011622, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.008090619268072937, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.008394845014391427, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.06392635382963369, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.11564177896580095, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.07585820910268946, range: [0, 0.3]}
  stance_sweep_F: {value: 0.027413972724547743, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.0002758953712254, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6269653758395133, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.15239353007710543, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.3246778420789422, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.058454057605623964, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.3487243452918142, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.09010768337187242, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.14857082758278037, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.32545357270156916, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.15868027441437355, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.025203791605114347, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.01780182779910234, range: [0, 0.15]}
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
