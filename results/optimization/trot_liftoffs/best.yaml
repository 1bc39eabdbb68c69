# Made by: felis optimize configs/optimize/trot_liftoffs.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'trot_liftoffs': CMA-ES, the best candidate evaluated in the whole run.
# cost = 4341.11235416978, trot.survival = 0, trot.phase_error = 0.10600717459584741, trot.steady_speed = 0.4051720603873035, trot.duty_factor = 0.6913031397610447, trot.foot_clearance = 0.02430728415642107, trot.forward_fraction = 1, trot.short_liftoffs = 3
# Generation 30, seed 54, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/trot_liftoffs/ by default).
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
  G_IP_F: {value: 0.2863711768823795, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 713.9876440070831, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6198555978467042, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 97.13587868798248, range: [0, 400]}
  G_VA_Y: {value: 0.3964842738916774, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.5659227470215318, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 55.46054644021942, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.3184711188415538, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.04768340465228747, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3433812492573092, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 494.8563632994735, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.22596274506099964, range: [0, 1]}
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
  G_stance_L: {value: 26.0440831817108, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 21.58481522142663, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 16.42590040206541, range: [5, 80]}
  G_swing_V: {value: 0.2656500291342328, range: [0, 2]}
  G_tilt_roll: {value: 34.345477083063294, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.19537789886369566, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.06788768931100167, range: [0.02, 0.15]}
  lambda_IP: {value: -0.06376433221186091, range: [-0.2, 0]}
  lambda_BFA: {value: 0.020623227515961462, range: [0, 0.2]}
  lambda_VA: {value: 0.18635147179285272, range: [0, 0.2]}
  lambda_BFP: {value: -0.19402310180657084, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.1859095449954167, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.0328789898355427, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3570464984446296, range: [-0.4, 0]}
  lambda_EE: {value: 0.07913503236202624, range: [0, 0.4]}
  lambda_WF: {value: -0.05392440667158279, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1087742235570566, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.05766875697256608, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.1184756237857361, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.07279181026417447, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.021878995888973313, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.053104795077426416, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08725930811362619, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.033162030709146695, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.007161359180014218, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.00036333815520687984, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.10238496271638899, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12154111296601683, range: [0, 0.3]}
  stance_sweep_F: {value: 0.06990652615355061, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.208401087643486, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.7290429815041167, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.19159777313941534, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.15891220899373465, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.13163331921941251, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.14518302860196408, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.17982424016496068, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.05446424173716374, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.05041568307244453, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.22037235864239155, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.06475810432813937, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.02605024644792711, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.15444852080529464, range: [0, 2]}
  G_RG_VA: {value: 0.22222403985053643, range: [0, 1]}
  pf_stance_drive_H: {value: 0.6457790768774553, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8866279385406076, range: [0, 1]}
  G_RG_BFP: {value: 0.6446048471882948, range: [0, 2]}
  G_heave_rate: {value: 3.24295918686283, range: [0, 10]}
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
