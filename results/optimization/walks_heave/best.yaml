# Made by: felis optimize configs/optimize/walks_heave.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walks_heave': CMA-ES, the best candidate evaluated in the whole run.
# cost = 5092.983459178515, walk.survival = 0, slow.survival = 0, walk.phase_error = 0.005909924392086374, slow.phase_error = 0.0693156825217972, walk.steady_speed = 0.2993406577700817, slow.steady_speed = 0.17635643077840732, speed_order[walk>slow] = -0.07007729775815216, slow.cycle = 0.914999999999493, walk.cycle = 0.7699999999995732, walk.stride_length = 0.23049230648283514, slow.stride_length = 0.16136613416215329, walk.duty_factor = 0.6079466518477354, slow.duty_factor = 0.8024451236454571, walk.foot_clearance = 0.02420848648473148, slow.foot_clearance = 0.024425919453887928, walk.forward_fraction = 1, slow.forward_fraction = 0.9916666666666667, walk.short_liftoffs = 21, slow.short_liftoffs = 20
# Generation 20, seed 59, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walks_heave/ by default).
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
  G_IP_F: {value: 0.20291803556182342, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 657.2751867799617, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6565590004927676, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 74.405382910347, range: [0, 400]}
  G_VA_Y: {value: 0.398695190404862, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.2656955289816053, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 55.12628930532146, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.2912976506299099, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.16062403516563736, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.33033121155453127, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 519.5774853789484, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.31175553771379355, range: [0, 1]}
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
  G_stance_L: {value: 21.97106569921688, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 32.90973353376939, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 21.262574570823055, range: [5, 80]}
  G_swing_V: {value: 0.39168612044432843, range: [0, 2]}
  G_tilt_roll: {value: 35.234330384739664, range: [0, 80]}
  G_tilt_pitch: {value: 3.922296948065779, range: [0, 10]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.2159851341871661, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.0640544775509631, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07024411091148795, range: [-0.2, 0]}
  lambda_BFA: {value: 0.022672515625566613, range: [0, 0.2]}
  lambda_VA: {value: 0.1730079858084624, range: [0, 0.2]}
  lambda_BFP: {value: -0.17743866723027993, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.19401891487505746, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.031792664865974735, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.35765437533867395, range: [-0.4, 0]}
  lambda_EE: {value: 0.07762772851491499, range: [0, 0.4]}
  lambda_WF: {value: 0.011446909898591566, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.09326018433048544, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.03738277891647968, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10463576812346914, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.09196460298443454, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.008843189672352095, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.05084781595861356, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.1022750906770606, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05670169199768019, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.016449670592856087, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.044713777151288644, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.08180030478297738, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12013964863925124, range: [0, 0.3]}
  stance_sweep_F: {value: 0.07643966510171826, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.230562843213141, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.5844148568520076, range: [0, 2]}
  swing_reach_onset: {value: 0.6327125097455519, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.17623817426017074, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.1588734832126518, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.08633975556888279, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.18647330268836043, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.21171407146975846, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.07944525881580354, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: 0.06274237916897965, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1422760743133166, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.07047381504358363, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.020246478845263746, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.3364992496502545, range: [0, 2]}
  G_RG_VA: {value: 0.31550503468058433, range: [0, 1]}
  pf_stance_drive_H: {value: 0.6098034417313963, range: [0, 1]}
  pf_stance_drive_F: {value: 0.7805197734481905, range: [0, 1]}
  G_RG_BFP: {value: 0.45611956269404935, range: [0, 2]}
  G_heave_rate: {value: 3.0361555378257172}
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
