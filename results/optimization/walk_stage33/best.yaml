# Made by: felis optimize walk_stage33.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage33': CMA-ES, the best candidate evaluated in the whole run.
# cost = 830.2823112876125, trot.survival = 0, trot.phase_error = 0.06861749884581947, trot.steady_speed = 0.4572883290582254, trot.cycle = 0.5599999999996896, trot.duty_factor = 0.6764473684210527, trot.foot_clearance = 0.0005673826342171562, trot.forward_fraction = 1, trot.short_liftoffs = 128
# Generation 10, seed 33, population 10.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage33/ by default).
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
  G_IP_F: {value: 1.4210955207654627}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 908.0682903601504}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6941890774297407}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 116.00450667726358}
  G_VA_Y: {value: 0.2666916168710166, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 56.45671790574901}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.344514195688361}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.14918078354691067}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3774443185324044}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 417.1290700730564}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.1982021622474398}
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
  G_stance_L: {value: 13.173718356249742}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 12.338619870684889}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 5.17504124041165}
  G_swing_V: {value: 0.5794225674241683}
  G_tilt_roll: {value: 20.281256838227634}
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
  lambda_IP: {value: -0.07423706903655157}
  lambda_BFA: {value: 0.056966590157106714}
  lambda_VA: {value: 0.1479776761306172}
  lambda_BFP: {value: -0.13738168307938572}
  lambda_SF: {value: -0.12127834789038339}
  lambda_SE: {value: 0.0366362093235857}
  lambda_EF: {value: -0.35805696167797835}
  lambda_EE: {value: 0.031568443007642284}
  lambda_WF: {value: 0.106525396309099}
  lambda_WE: {value: -0.15306954048371393}
  lambda_stance_IP: {value: -0.06387416972200896}
  lambda_stance_BFA: {value: -0.08098666056051726}
  lambda_stance_BFP: {value: 0.06245046993115248}
  lambda_stance_VA: {value: -0.019030832329821078}
  lambda_stance_SF: {value: 0.0482339091752033}
  lambda_stance_SE: {value: 0.07100646800755893}
  lambda_stance_EF: {value: 0.014864027062941945}
  lambda_stance_EE: {value: -0.0024347911235672332}
  lambda_stance_WF: {value: -0.05402094528537235}
  lambda_stance_WE: {value: -0.13293001489644016}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.07619356615247429}
  stance_sweep_F: {value: 0.031603266706314255}
  G_tilt_roll_rate: {value: 3.8383449669196854}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.5948806338066259}
  lambda_reach_IP: {value: -0.09919698218774117}
  lambda_reach_BFA: {value: 0.32791645600405733}
  lambda_reach_BFP: {value: 0.01682280882856988}
  lambda_reach_VA: {value: 0.28672150965767335}
  lambda_reach_SF: {value: -0.06403739871796107}
  lambda_reach_SE: {value: 0.09772264738605521}
  lambda_reach_EF: {value: -0.32749611411621604}
  lambda_reach_EE: {value: -0.13804898581086877}
  swing_landing_timeout_H: {value: 0.027519235223255153}
  swing_landing_timeout_F: {value: 0.009774727103082508}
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
