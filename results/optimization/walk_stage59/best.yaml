# Made by: felis optimize configs/optimize/walk_stage59.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage59': CMA-ES, the best candidate evaluated in the whole run.
# cost = 6699.304196144434, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06427196272054991, slow.phase_error = 0.047152694773840875, trot.phase_error = 0.03348826442474495, walk.steady_speed = 0.2709750568609243, slow.steady_speed = 0.17849114288524973, trot.steady_speed = 0.509443141297462, speed_order[walk>slow] = -0.03893657111009968, speed_order[trot>walk] = -0.17072432022130662, slow.cycle = 0.9449999999994761, walk.cycle = 0.7999999999999297, trot.cycle = 0.41499999999977, walk.stride_length = 0.2167800454887204, slow.stride_length = 0.1686741300264675, walk.duty_factor = 0.6357321478188386, slow.duty_factor = 0.7432620172270075, trot.duty_factor = 0.6443456515698806, walk.foot_clearance = 0.02275078119252729, slow.foot_clearance = 0.021354684741935095, trot.foot_clearance = 0.021406982348247092, walk.forward_fraction = 1, slow.forward_fraction = 0.9972222222222222, trot.forward_fraction = 1, walk.short_liftoffs = 7, slow.short_liftoffs = 12, trot.short_liftoffs = 3, trot.swing_duration = 0.14674418604652234
# Generation 30, seed 59, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage59/ by default).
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
  G_IP_F: {value: 0.03177597462007463, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 606.8420043564649, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.7043732267028667, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 67.8904076225845, range: [0, 400]}
  G_VA_Y: {value: 0.36241342094490697, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.31405440092310133, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 52.593500421021396, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.0332063590967467, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.1948732676465594, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.384490425821701, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 478.7300249339849, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.31720794749517933, range: [0, 1]}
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
  G_stance_L: {value: 22.19885191640976, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 31.71873459597922, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 25.265425630687325, range: [5, 80]}
  G_swing_V: {value: 0.3440781635966169, range: [0, 2]}
  G_tilt_roll: {value: 32.45086545175169, range: [0, 80]}
  G_tilt_pitch: {value: 4.7042237624093595, range: [0, 10]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.205923304654396, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.059584551248557154, range: [0.02, 0.15]}
  lambda_IP: {value: -0.07069427874155064, range: [-0.2, 0]}
  lambda_BFA: {value: 0.014461831826433836, range: [0, 0.2]}
  lambda_VA: {value: 0.17689030819344015, range: [0, 0.2]}
  lambda_BFP: {value: -0.19318816271330744, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.17290459646147677, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.018333811096220724, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3853958426757763, range: [-0.4, 0]}
  lambda_EE: {value: 0.08041680593598029, range: [0, 0.4]}
  lambda_WF: {value: 0.017261012917858552, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.0985385554703473, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.000664721658195767, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09048932477674439, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.09243568318479067, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.008580214456372554, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.037336594762020205, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.13226626902513908, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.026556093379020974, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.01179926972903438, range: [-0.15, 0]}
  lambda_stance_WF: {value: 0.034958543461575155, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07268432481422124, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.12542969401590712, range: [0, 0.3]}
  stance_sweep_F: {value: 0.07921837515890273, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.5510039856431446, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.5901796886138202, range: [0, 2]}
  swing_reach_onset: {value: 0.6473787782046904, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.16345488700989064, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2515334217839293, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.09668582888488028, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.23910299482677624, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.17182265963773452, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: -0.12259653764635661, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: 0.0890821357026448, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.1115944034773661, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.09549233692011272, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.01382163693871594, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.2790985873822953, range: [0, 2]}
  G_RG_VA: {value: 0.3133494071577645, range: [0, 1]}
  pf_stance_drive_H: {value: 0.5546995259329635, range: [0, 1]}
  pf_stance_drive_F: {value: 0.8378668083029267, range: [0, 1]}
  G_RG_BFP: {value: 0.4791710817449994, range: [0, 2]}
  G_heave_rate: {value: 1.4618123217269168, range: [0, 10]}
  heave_drive_slope: {value: 9.186402092359069, range: [0, 20]}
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
