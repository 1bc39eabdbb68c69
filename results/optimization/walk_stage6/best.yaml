# Made by: felis optimize configs/optimize/walk_stage6.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage6': CMA-ES, the best candidate evaluated in the whole run.
# cost = 243.88634037809538, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06629496363214116, slow.phase_error = 0.06803235369297556, trot.phase_error = 0.057219483305360475, walk.steady_speed = 0.14311929696345996, slow.steady_speed = 0.14133699436152125, trot.steady_speed = 0.28623971175141744, speed_order[walk>slow] = 0.033551945988441606, speed_order[trot>walk] = -0.1073405905470925, slow.cycle = 1.2949999999992823, walk.cycle = 0.9850000000003291, trot.cycle = 0.5950000000001987, walk.stride_length = 0.14097250750905516, slow.stride_length = 0.18303140769806858, walk.duty_factor = 0.839, slow.duty_factor = 0.806, trot.duty_factor = 0.693, walk.foot_clearance = 0.002644355615825473, slow.foot_clearance = 0.013493169320405441, trot.foot_clearance = 0.012299194958848278, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 37, slow.short_liftoffs = 46, trot.short_liftoffs = 34
# Generation 40, seed 6, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage6/ by default).
parameters:
  phi_1_H: {value: 10.970589571348395, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: -8.89783385920332, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -5.059139075825479, paper: 3.934}
  phi_2_F: {value: 10.46516845032414, paper: 0.0143}
  psi_1_H: {value: 16.522807485385925, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 41.08509304593843, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 14.396626135763325, paper: 1.32}
  psi_2_F: {value: 37.113216714403244, paper: 32.12}
  G_BFA_F: {value: 1.0442153352265824, paper: 3.455}
  G_IP_F: {value: 1.7177071728065116, range: [0, 4]}
  G_BFA_L: {value: 848.9695688567846, paper: 1080}
  G_IP_L: {value: 722.4736899544185, range: [0, 1100]}
  l_off_BFA: {value: 0.00032191543442513615, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.18839705596625, paper: 3.51}
  G_VA_F: {value: 1.3005578584121908, range: [0, 3]}
  C_BFP_s: {value: 0.37033198745802876, paper: 0.9846}
  G_BFA_Y: {value: 0.42443582994814}
  G_IP_Y: {value: 0.09686080440834724, range: [0, 1]}
  G_BFA_LS: {value: 186.78288249356854, paper: 238.2}
  G_IP_LS: {value: 120.515391580576, range: [0, 400]}
  G_VA_Y: {value: 0.2790116861725354, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8012864474748848, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.008483073297873294, paper: 0.199}
  G_BFP_FS: {value: 0.06229178475322139, paper: 0.379}
  G_SF_F: {value: 5.447467715711754, paper: 6.952}
  G_SF_L: {value: 117.24913298439425, paper: 50.2}
  G_SE_L: {value: 53.75952980209439, range: [50, 150]}
  l_off_SF: {value: 0.000286028096049284, paper: 7.3e-05}
  G_SF_FA: {value: 2.280268144219214, paper: 2.02}
  G_SE_F: {value: 149.2258387845997, paper: 255.199}
  G_EE_F: {value: 0.710862450290726}
  C_EE: {value: 0.931726610993468, paper: 0.73}
  G_WF_F: {value: 0.782367324537216}
  C_WF: {value: 0.3329346068021362, paper: 0.2058}
  G_SF_Y: {value: 0.3852544222462424, paper: 0.009}
  G_SE_Y: {value: 0.1475969793538785, range: [0, 1]}
  G_EF_Y: {value: 0.41972389124637155, paper: 0.017}
  G_EE_Y: {value: 0.5957263834489076, range: [0, 1]}
  G_EF_L: {value: 80.03868443429421, paper: 543.8}
  G_EE_L: {value: 191.5037160602039, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3581799803761018, paper: 0.095}
  G_WE_Y: {value: 0.49939499788081587, range: [0, 1]}
  S0_IP: {value: 0.249403721210994, range: [0, 0.7]}
  S0_BFA: {value: 0.22730281806395017, range: [0, 0.7]}
  S0_BFP: {value: 0.18831814276159758}
  S0_VA: {value: 0.37449530852095797}
  S0_SF: {value: 0.07841411625989853, range: [0, 0.7]}
  S0_SE: {value: 0.15296976936068954, range: [0, 0.7]}
  S0_EF: {value: 0.29531578104554657}
  S0_EE: {value: 0.3599299272817927}
  S0_WF: {value: 0.16047542601507583}
  S0_WE: {value: 0.027999708493935578}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.08056075764446609}
  G_stance_L: {value: 26.064300214671384}
  G_stance_V: {value: 0.7711184272839078}
  G_stance_Lp: {value: 29.149619779279313, range: [0, 60]}
  G_stance_Vp: {value: 0.8211007557679769, range: [0, 2]}
  G_swing_L: {value: 7.363441449389196, range: [5, 80]}
  G_swing_V: {value: 0.6830802481125141}
  G_tilt_roll: {value: 25.065771531665614}
  G_tilt_pitch: {value: 0.12821439147105007}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1444847344452108}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.03, range: [0.03, 0.4]}
  lambda_IP: {value: -0.08286850327017005, range: [-0.2, 0]}
  lambda_BFA: {value: 0.07284170382865733, range: [0, 0.2]}
  lambda_VA: {value: 0.12802753058212182}
  lambda_BFP: {value: -0.11100249465784325}
  lambda_SF: {value: -0.0951187272725605}
  lambda_SE: {value: 0.06390752398958384}
  lambda_EF: {value: -0.1510998922792243}
  lambda_EE: {value: 0.08627541823321974}
  lambda_WF: {value: 0.078174033076504}
  lambda_WE: {value: -0.15130871386163822}
  lambda_stance_IP: {value: -0.05340757413139014, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09621200609709832, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.11389028801103454}
  lambda_stance_VA: {value: -0.027569106588903665}
  lambda_stance_SF: {value: 0.04460260221651818, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.11266373081517085, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05756319709491436}
  lambda_stance_EE: {value: 0}
  lambda_stance_WF: {value: -0.049354844985427665}
  lambda_stance_WE: {value: -0.07430250388204479}
  stance_sweep_H: {value: 0.06483892943795018, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0334151506737221, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.8359066363170702}
  G_tilt_pitch_rate: {value: 0.13298016529423684}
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
  stretch_rectification: none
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
