# Made by: felis optimize configs/optimize/walk_stage42.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage42': CMA-ES, the best candidate evaluated in the whole run.
# cost = 2542.4327137960254, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.0280180090528237, slow.phase_error = 0.07027106956411866, trot.phase_error = 0.07924809898523155, walk.steady_speed = 0.31680829542677885, slow.steady_speed = 0.22543633218606604, trot.steady_speed = 0.40752791719487536, speed_order[walk>slow] = -0.035012880194196294, speed_order[trot>walk] = -0.011517547911401804, slow.cycle = 0.9999999999994458, walk.cycle = 0.8049999999995539, trot.cycle = 0.4650000000003196, walk.stride_length = 0.25503067781841565, slow.stride_length = 0.22543633218594109, walk.duty_factor = 0.621005834954154, slow.duty_factor = 0.7040844679077521, trot.duty_factor = 0.7454848569046958, walk.foot_clearance = 0.02903219693370063, slow.foot_clearance = 0.009583835895749203, trot.foot_clearance = 0.026847434937654572, walk.forward_fraction = 1, slow.forward_fraction = 0.9833333333333333, trot.forward_fraction = 1, walk.short_liftoffs = 21, slow.short_liftoffs = 58, trot.short_liftoffs = 39
# Generation 40, seed 42, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage42/ by default).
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
  G_IP_F: {value: 1.1971820585989146, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 748.9706719995195, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.8726766799617469, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 120.62266657264668, range: [0, 400]}
  G_VA_Y: {value: 0.3715749524515298, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7360206674724327, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 60.339499618847015, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.7447113063234146, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.15048289145015964, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.3712050790754353, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 355.2723825436273, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.17918631691199802, range: [0, 1]}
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
  G_stance_L: {value: 16.40214317292819, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 16.167559960938622, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 9.565178989414578, range: [5, 80]}
  G_swing_V: {value: 0.5607998297850632, range: [0, 2]}
  G_tilt_roll: {value: 15.299457477049522, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.18068602010135199, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.07202446909792948, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07444540456536534, range: [-0.2, 0]}
  lambda_BFA: {value: 0.043692794048866224, range: [0, 0.2]}
  lambda_VA: {value: 0.1363510012374163, range: [0, 0.2]}
  lambda_BFP: {value: -0.11547704561631064, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.14179703477723996, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.027513993868515454, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3394453123969393, range: [-0.4, 0]}
  lambda_EE: {value: 0.04413433729307173, range: [0, 0.4]}
  lambda_WF: {value: 0.06525357954852662, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.10518879546732648, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.02929630888901071, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.06399512562372534, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05117851242974104, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.0011110880413557726, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.03183264028808665, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.05135268895872294, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.03630948433843544, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.03658127311341204, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04140038493489163, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.1314150933685073, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12234649880585577, range: [0, 0.3]}
  stance_sweep_F: {value: 0.047151987110345246, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.6345242108371525, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.6942018258287618, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.10729358248397379, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2936967983044041, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: -0.05600835781577501, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: 0.2730575421153056, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.14485435035975336, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.1328929895254633, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.34041563032298156, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.2056413925482098, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.023241528171128123, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.013332790546499218, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.11079197573499773, range: [0, 2]}
  G_RG_VA: {value: 0.08847412203802207, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9490380495712194, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9584359191158287, range: [0, 1]}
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
