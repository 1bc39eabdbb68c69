# Made by: felis optimize configs/optimize/walk_stage16.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage16': CMA-ES, the best candidate evaluated in the whole run.
# cost = 700.8320916164304, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.05016731813368436, slow.phase_error = 0.041175228834082256, trot.phase_error = 0.03975553440922486, walk.steady_speed = 0.1698182812260971, slow.steady_speed = 0.12997349352611695, trot.steady_speed = 0.19401275282179672, speed_order[walk>slow] = -0.007351414318450905, speed_order[trot>walk] = 0.01826009871082465, slow.cycle = 1.079999999999428, walk.cycle = 1.0950000000003657, trot.cycle = 0.6099999999999328, walk.stride_length = 0.18595101794263844, slow.stride_length = 0.14037137300813196, walk.duty_factor = 0.8018894137260351, slow.duty_factor = 0.7263128646846346, trot.duty_factor = 0.7318699638788553, walk.foot_clearance = 0.009641968655714431, slow.foot_clearance = 0.011907821462633094, trot.foot_clearance = 0.012959379658434545, walk.forward_fraction = 1, slow.forward_fraction = 0.9611111111111111, trot.forward_fraction = 1, walk.short_liftoffs = 27, slow.short_liftoffs = 17, trot.short_liftoffs = 41
# Generation 12, seed 16, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage16/ by default).
parameters:
  phi_1_H: {value: 15.884498591718103, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 17.952700229412184, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -14.6064694000842, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: -0.7744995338183033, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 56.587650010364264, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 39.09365102623173, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 23.62595985186417, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 50.581510922719914, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.39734950359829, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.794090150805504, range: [0, 4]}
  G_BFA_L: {value: 867.1134148900526, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 923.1064680916679, range: [0, 1100]}
  l_off_BFA: {value: 0.00031731006480538535, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.1353452707125142, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.7708092190954215, range: [0, 3]}
  C_BFP_s: {value: 0.08274629781753122, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.5093957757528725, range: [0, 1]}
  G_IP_Y: {value: 0.13785091490285586, range: [0, 1]}
  G_BFA_LS: {value: 206.17081715991552, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 110.58801631310915, range: [0, 400]}
  G_VA_Y: {value: 0.28183236648758186, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9050491030895308, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.01485960766901483, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.10191368475274999, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.191168867217997, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 94.58477398162928, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 51.96903938759681, range: [50, 150]}
  l_off_SF: {value: 0.0002959892375358864, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.8134577321754137, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 122.93761861815463, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.6757890772436405, range: [0, 7]}
  C_EE: {value: 0.9048160897415198, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.948050609325064, range: [0, 1]}
  C_WF: {value: 0.31403065697337973, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.13808240908143585, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.0929426006691267, range: [0, 1]}
  G_EF_Y: {value: 0.3931154950229257, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.23387880562974536, range: [0, 1]}
  G_EF_L: {value: 134.02761628068285, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 458.58684857108665, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.38759531593625896, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.024528833794617812, range: [0, 1]}
  S0_IP: {value: 0.009207581054674622, range: [0, 0.7]}
  S0_BFA: {value: 0.32531245596722735, range: [0, 0.7]}
  S0_BFP: {value: 0.21418832414984487, range: [0, 0.7]}
  S0_VA: {value: 0.28361171306170496, range: [0, 0.7]}
  S0_SF: {value: 0.052073433160924144, range: [0, 0.7]}
  S0_SE: {value: 0.03476656439502742, range: [0, 0.7]}
  S0_EF: {value: 0.35542747941871566, range: [0, 0.7]}
  S0_EE: {value: 0.3794900223403139, range: [0, 0.7]}
  S0_WF: {value: 0.23722850342926477, range: [0, 0.7]}
  S0_WE: {value: 0.06990089175173489, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.24624696153809042, range: [0, 1]}
  G_stance_L: {value: 31.237706578915585, range: [5, 100]}
  G_stance_V: {value: 0.4186089368341902, range: [0, 2]}
  G_stance_Lp: {value: 35.40710491506195, range: [0, 60]}
  G_stance_Vp: {value: 0.4472026662932578, range: [0, 2]}
  G_swing_L: {value: 7.185557740428187, range: [5, 80]}
  G_swing_V: {value: 0.79761047804636, range: [0, 2]}
  G_tilt_roll: {value: 20.949788331460546, range: [0, 30]}
  G_tilt_pitch: {value: 4.037022294427867, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.17458520796426294, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05823366233046037, range: [0.03, 1]}
  lambda_IP: {value: -0.07604129247430991, range: [-0.2, 0]}
  lambda_BFA: {value: 0.09255009233576755, range: [0, 0.2]}
  lambda_VA: {value: 0.13410375497608285, range: [0, 0.2]}
  lambda_BFP: {value: -0.13284631066560143, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.1250882832284768, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.02336111410062295, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.25743286897744583, range: [-0.4, 0]}
  lambda_EE: {value: 0.04651024622706095, range: [0, 0.4]}
  lambda_WF: {value: 0.08503642964892069, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.18573957087574566, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.06125198390644634, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10254003059840591, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05818377235839692, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.019764072953302014, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.038987987220380625, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09975300139161014, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.04613247731558034, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.029196944306052613, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.008515175380612208, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.08123308756687476, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15247743212798862, range: [0, 1]}
  stance_sweep_H: {value: 0.028975963077112983, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0025047620847159424, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.9432757996368961, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.07829218047509029, range: [0, 2]}
  swing_min_airborne: {value: 0.07861433286543758, range: [0, 0.16]}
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
