# Made by: felis optimize configs/optimize/walk_stage40.yaml --set generations=15
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage40': CMA-ES, the best candidate evaluated in the whole run.
# cost = 6397.6001675136295, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.04499318811553921, slow.phase_error = 0.07745199355817223, trot.phase_error = 0.09377740869981133, walk.steady_speed = 0.2983178204273046, slow.steady_speed = 0.25744009809929047, trot.steady_speed = 0.3826494464451719, speed_order[walk>slow] = 0.02348230219680847, speed_order[trot>walk] = -0.009752170911041136, slow.cycle = 0.9899999999999821, walk.cycle = 0.8150000000009959, trot.cycle = 0.4799999999997339, walk.stride_length = 0.24312902364855035, slow.stride_length = 0.254865697118293, walk.duty_factor = 0.5929424840233398, slow.duty_factor = 0.6662961933870519, trot.duty_factor = 0.7268685746040566, trot.foot_clearance = 0.02741049483630532, walk.foot_clearance = 0.03586572043162443, slow.foot_clearance = 0.0110169956009917, walk.forward_fraction = 1, slow.forward_fraction = 0.9972222222222222, trot.forward_fraction = 1, walk.short_liftoffs = 28, slow.short_liftoffs = 56, trot.short_liftoffs = 37
# Generation 15, seed 40, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage40/ by default).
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
  G_IP_F: {value: 1.7858793844549505, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 819.9482104064348, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.8263065832269425, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 105.61665187813766, range: [0, 400]}
  G_VA_Y: {value: 0.35174329782578506, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8822573864067924, paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 65.80590327280646, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 1.4345856768267173, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.08689916122982057, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.4645630135389045, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 341.6586195503546, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.22650776462222477, range: [0, 1]}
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
  G_stance_L: {value: 21.627457278572248, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 16.289598210253565, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 9.535130913669523, range: [5, 80]}
  G_swing_V: {value: 0.5062854883545465, range: [0, 2]}
  G_tilt_roll: {value: 19.266386385479713, range: [0, 80]}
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
  lambda_IP: {value: -0.0783627305271228, range: [-0.2, 0]}
  lambda_BFA: {value: 0.0368236910527158, range: [0, 0.2]}
  lambda_VA: {value: 0.13532287646962673, range: [0, 0.2]}
  lambda_BFP: {value: -0.144811209655127, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.13131452281754674, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.04275337435403623, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.31129716623637255, range: [-0.4, 0]}
  lambda_EE: {value: 0.025336710913881073, range: [0, 0.4]}
  lambda_WF: {value: 0.06215657681232763, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.12740679038583896, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06209349387234522, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.08453672939392945, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05979525724002009, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.004135275853790321, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03274194972725925, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.03734716031734296, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.0444409496177785, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.022710861090682107, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.042303600527687814, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.15, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.10857616746079007, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0311467209434974, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 4.135233207750631, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6892306094901776, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.1015506664719236, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.3409444017257914, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.04814286103481804, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.35, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.1335540683724025, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.12242020992402367, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.3140713635543681, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.16649224361855003, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.0346326144241618, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.01957765245390917, range: [0, 0.15]}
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
