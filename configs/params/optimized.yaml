# Made by: felis optimize configs/optimize/walk_stage34.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage34': CMA-ES, the best candidate evaluated in the whole run.
# cost = 1967.6241266327497, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.03115052863931911, slow.phase_error = 0.11104880923920057, trot.phase_error = 0.054659541901668884, walk.steady_speed = 0.36678640155093967, slow.steady_speed = 0.2529328721376263, trot.steady_speed = 0.43759749526365965, speed_order[walk>slow] = -0.050620311378906824, speed_order[trot>walk] = 0.02088550667501493, slow.cycle = 1.0199999999994347, walk.cycle = 0.8000000000009777, trot.cycle = 0.47500000000058046, walk.stride_length = 0.29342912124111037, slow.stride_length = 0.2579915295802358, walk.duty_factor = 0.6051315789473685, slow.duty_factor = 0.680921052631579, trot.duty_factor = 0.7103947368421053, walk.foot_clearance = 0.015189792850006226, slow.foot_clearance = 0.01130931287597264, trot.foot_clearance = 0.003556385603604153, walk.forward_fraction = 1, slow.forward_fraction = 0.9986842105263158, trot.forward_fraction = 1, walk.short_liftoffs = 187, slow.short_liftoffs = 161, trot.short_liftoffs = 136
# Generation 8, seed 34, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage34/ by default).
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
  G_IP_F: {value: 1.2727222421077098, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 893.770901248802, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7795327782576638, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 113.9427568078823, range: [0, 400]}
  G_VA_Y: {value: 0.2666916168710166, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 58.960849320181715, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.2974740773604412, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.1257897504227863, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3258542797442846, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 434.35046005886045, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.19034785802574622, range: [0, 1]}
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
  G_stance_L: {value: 16.164245579724085, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 12.012538571118585, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 6.347840539914666, range: [5, 80]}
  G_swing_V: {value: 0.5794204974004509, range: [0, 2]}
  G_tilt_roll: {value: 18.284708099758365, range: [0, 80]}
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
  lambda_IP: {value: -0.07437233177324773, range: [-0.2, 0]}
  lambda_BFA: {value: 0.067598837110687, range: [0, 0.2]}
  lambda_VA: {value: 0.14535248540257967, range: [0, 0.2]}
  lambda_BFP: {value: -0.1338565666845857, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.1189649490250532, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.030372267932938575, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3590971034284675, range: [-0.4, 0]}
  lambda_EE: {value: 0.026152177713366417, range: [0, 0.4]}
  lambda_WF: {value: 0.09905663263947889, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.15386449747027917, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06055555596593697, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08463188039614704, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.06881089731569402, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.018323901381084678, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.0506048473469577, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.07478934683255635, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: 0.006791544660859212, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.010139600375466672, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.05867256749626918, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.12468240174178075, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.08284722979612082, range: [0, 0.3]}
  stance_sweep_F: {value: 0.03115888054410559, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.058577585004955, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.5984314066258172, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.08023706856786274, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.33356404767416714, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.0028797922363107045, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.27537674585209504, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.07022382966109829, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.0912817181437647, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.32278079969306006, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1383562159139309, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.023992026870579088, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.011259034080184267, range: [0, 0.15]}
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
