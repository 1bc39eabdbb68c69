# Made by: felis optimize configs/optimize/walk_stage41.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage41': CMA-ES, the best candidate evaluated in the whole run.
# cost = 5679.3401634220345, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.013891845399674696, slow.phase_error = 0.08547216671973201, trot.phase_error = 0.08655595571825647, walk.steady_speed = 0.3110166247582438, slow.steady_speed = 0.26285138467859986, trot.steady_speed = 0.39950941616754454, speed_order[walk>slow] = 0.017547606090005996, speed_order[trot>walk] = -0.010738635219739778, slow.cycle = 0.9799999999994569, walk.cycle = 0.8099999999995511, trot.cycle = 0.46999999999994824, walk.stride_length = 0.25192346605403787, slow.stride_length = 0.2575943569848851, walk.duty_factor = 0.6304529035843289, slow.duty_factor = 0.6590719644345652, trot.duty_factor = 0.7574326201722701, trot.foot_clearance = 0.029103072798747347, walk.foot_clearance = 0.0201746035992223, slow.foot_clearance = 0.013660767730992894, walk.forward_fraction = 0.9972222222222222, slow.forward_fraction = 0.9388888888888889, trot.forward_fraction = 1, walk.short_liftoffs = 48, slow.short_liftoffs = 60, trot.short_liftoffs = 36
# Generation 40, seed 41, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage41/ by default).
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
  G_IP_F: {value: 1.6495817724860022, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 771.7922782069945, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7023099026783477, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 116.84306716917288, range: [0, 400]}
  G_VA_Y: {value: 0.36092213678717405, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7753369991268295, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 68.08344664551434, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.6315853857298404, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.08081193141387764, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.4365360000709439, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 360.5619295663154, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.23882157641009324, range: [0, 1]}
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
  G_stance_L: {value: 19.982639563292786, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 18.04353387068012, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 10.531998515815575, range: [5, 80]}
  G_swing_V: {value: 0.5758220165920012, range: [0, 2]}
  G_tilt_roll: {value: 13.475988993931967, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.17633931264873512, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.07548850954291786, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07050141852632633, range: [-0.2, 0]}
  lambda_BFA: {value: 0.028601876820313957, range: [0, 0.2]}
  lambda_VA: {value: 0.13606352395028481, range: [0, 0.2]}
  lambda_BFP: {value: -0.1342119381325911, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.13260159926926351, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.041412608044094974, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.33413126409909094, range: [-0.4, 0]}
  lambda_EE: {value: 0.02978778853772614, range: [0, 0.4]}
  lambda_WF: {value: 0.07017895267321311, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.128948874682557, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.069429880151342, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08443548653635022, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.06429153161316843, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.0033683192007819126, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.045207594143199956, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.044728594576499504, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.040411097082757357, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.022355109341738854, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.052364619705500104, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.13891786645802512, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.10713588848124947, range: [0, 0.3]}
  stance_sweep_F: {value: 0.03372503619431963, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.261654496617671, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.7168802820192396, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.15049035181372306, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.34033458091144025, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.05571284549349345, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.33176205281333365, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.14946135970140484, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.10167274103107032, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.34268084373683233, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.13810426957191116, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.027724786389080054, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.0237147989017008, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.0503967970730879, range: [0, 2]}
  G_RG_VA: {value: 0.02646543414683966, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9761964457239292, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9794985686843959, range: [0, 1]}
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
