# Made by: felis optimize configs/optimize/walk_stage44.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage44': CMA-ES, the best candidate evaluated in the whole run.
# cost = 3478.6398170824, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.014634561878571928, slow.phase_error = 0.05734288206347671, trot.phase_error = 0.14962306985872842, walk.steady_speed = 0.28226477435261643, slow.steady_speed = 0.24067226758434626, trot.steady_speed = 0.5356966451506865, speed_order[walk>slow] = 0.018575560127816415, speed_order[trot>walk] = -0.18286567720991598, slow.cycle = 0.9649999999994652, walk.cycle = 0.8150000000009959, trot.cycle = 0.46999999999973957, walk.stride_length = 0.23004579109766352, slow.stride_length = 0.23224873821876543, walk.duty_factor = 0.6254515143095304, slow.duty_factor = 0.6171158655181995, trot.duty_factor = 0.6621283689913865, walk.foot_clearance = 0.013712809281561428, slow.foot_clearance = 0.013929251246525928, trot.foot_clearance = 0.013427154710166417, walk.forward_fraction = 1, slow.forward_fraction = 0.9916666666666667, trot.forward_fraction = 1, walk.short_liftoffs = 22, slow.short_liftoffs = 27, trot.short_liftoffs = 88, trot.swing_duration = 0.1233720930232665
# Generation 40, seed 44, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage44/ by default).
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
  G_IP_F: {value: 0.8466853763034455, range: [0, 4]}
  G_BFA_L: {value: 896.4742436498977, paper: 1080}
  G_IP_L: {value: 726.0398433120996, range: [0, 1100]}
  l_off_BFA: {value: 0.000322494989566759, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3044689422581623, paper: 3.51}
  G_VA_F: {value: 0.6960002696873309, range: [0, 3]}
  C_BFP_s: {value: 0.1170039481744776, paper: 0.9846}
  G_BFA_Y: {value: 0.5018601569615706}
  G_IP_Y: {value: 0.16319322388548954}
  G_BFA_LS: {value: 205.79415634202212, paper: 238.2}
  G_IP_LS: {value: 153.1820030665216, range: [0, 400]}
  G_VA_Y: {value: 0.3577648932947056, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.7532724103920447, range: [0.1, 3], paper: 0.242}
  C_BFP: {value: 0.017536970742921473, paper: 0.199}
  G_BFP_FS: {value: 0.13358710321782813, paper: 0.379}
  G_SF_F: {value: 6.0584354052575256, paper: 6.952}
  G_SF_L: {value: 95.91942842430686, paper: 50.2}
  G_SE_L: {value: 57.88420256140325, range: [50, 150]}
  l_off_SF: {value: 0.00029356249771320207, paper: 7.3e-05}
  G_SF_FA: {value: 2.651836004477652, paper: 2.02}
  G_SE_F: {value: 119.30733725463755, paper: 255.199}
  G_EE_F: {value: 0.6298934134400601, range: [0, 7]}
  C_EE: {value: 0.9112526328198296, paper: 0.73}
  G_WF_F: {value: 0.9169055548186789}
  C_WF: {value: 0.31615921460195373, paper: 0.2058}
  G_SF_Y: {value: 0.1334998409176128, paper: 0.009}
  G_SE_Y: {value: 0.08891855488077255, range: [0, 1]}
  G_EF_Y: {value: 0.3562665510283706, paper: 0.017}
  G_EE_Y: {value: 0.4176751224480386, range: [0, 1]}
  G_EF_L: {value: 151.40519068227607, paper: 543.8}
  G_EE_L: {value: 404.16897865701986, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3684404058740928, paper: 0.095}
  G_WE_Y: {value: 0.17161085545124463, range: [0, 1]}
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
  G_stance_L: {value: 15.598809804538531, range: [5, 100]}
  G_stance_V: {value: 0.3410620229175665}
  G_stance_Lp: {value: 14.360724674249035, range: [0, 60]}
  G_stance_Vp: {value: 0.3543480905627774}
  G_swing_L: {value: 5.388048061184727, range: [5, 80]}
  G_swing_V: {value: 0.3997012994461471, range: [0, 2]}
  G_tilt_roll: {value: 13.639294760810062, range: [0, 80]}
  G_tilt_pitch: {value: 3.181828936226457}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.2020579801231303, range: [0.05, 0.35]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.06605029990027989, range: [0.02, 0.15]}
  lambda_IP: {value: -0.08720867224122367, range: [-0.2, 0]}
  lambda_BFA: {value: 0.04719409016101594, range: [0, 0.2]}
  lambda_VA: {value: 0.15217505959387628, range: [0, 0.2]}
  lambda_BFP: {value: -0.1070525337638256, range: [-0.35, 0.05]}
  lambda_SF: {value: -0.13649672072940316, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.028333505464867993, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.3448489788401419, range: [-0.4, 0]}
  lambda_EE: {value: 0.015773079995926583, range: [0, 0.4]}
  lambda_WF: {value: 0.04797340831209975, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.14629630744843725, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.02846941178468966, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.07582350001145016, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.037046202063393, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.016639167286336753, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.0330342205103271, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.04938233165417875, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.027890944029999996, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.032702579846350596, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.02732407169851711, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.14802244148132965, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15392471342104178}
  stance_sweep_H: {value: 0.11444684707998963, range: [0, 0.3]}
  stance_sweep_F: {value: 0.05396165084901745, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.488002130217883, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.06998742085092921}
  swing_reach_onset: {value: 0.713180490369889, range: [0.2, 1]}
  lambda_reach_IP: {value: -0.08750895541372292, range: [-0.35, 0.35]}
  lambda_reach_BFA: {value: 0.2794548879541528, range: [-0.35, 0.35]}
  lambda_reach_BFP: {value: 0.025284523961246676, range: [-0.35, 0.35]}
  lambda_reach_VA: {value: -0.22074278494057942, range: [-0.35, 0.35]}
  lambda_reach_SF: {value: -0.13575369738386076, range: [-0.35, 0.35]}
  lambda_reach_SE: {value: 0.06991665724419598, range: [-0.35, 0.35]}
  lambda_reach_EF: {value: -0.29459866658206907, range: [-0.35, 0.35]}
  lambda_reach_EE: {value: -0.2566234119521496, range: [-0.35, 0.35]}
  swing_landing_timeout_H: {value: 0.029773257357515216, range: [0.02, 0.25]}
  swing_landing_timeout_F: {value: 0.009484749732432893, range: [0, 0.15]}
  G_VA_Fleg: {value: 0.029073832570735814, range: [0, 2]}
  G_RG_VA: {value: 0.0852360337082332, range: [0, 1]}
  pf_stance_drive_H: {value: 0.9244723416659377, range: [0, 1]}
  pf_stance_drive_F: {value: 0.9660993980387305, range: [0, 1]}
  G_RG_BFP: {value: 0.10788487454596103, range: [0, 2]}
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
