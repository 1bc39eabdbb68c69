# Made by: felis optimize configs/optimize/walk_stage17.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage17': CMA-ES, the best candidate evaluated in the whole run.
# cost = 649.8929930087851, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.07566029887087966, slow.phase_error = 0.048364598707999806, trot.phase_error = 0.028650829587691773, walk.steady_speed = 0.16735331572515225, slow.steady_speed = 0.1358575843406805, trot.steady_speed = 0.2081882072544703, speed_order[walk>slow] = 0.0024686647006983697, speed_order[trot>walk] = 0.0010034374019700087, slow.cycle = 1.134999999999371, walk.cycle = 1.0949999999998794, trot.cycle = 0.444999999999951, walk.stride_length = 0.18325188071902151, slow.stride_length = 0.1541983582265869, walk.duty_factor = 0.8338427340928035, slow.duty_factor = 0.8030008335648792, trot.duty_factor = 0.7343706585162545, walk.foot_clearance = 0.008426458473108082, slow.foot_clearance = 0.007761467748874412, trot.foot_clearance = 0.010514914361245986, walk.forward_fraction = 1, slow.forward_fraction = 1, trot.forward_fraction = 1, walk.short_liftoffs = 77, slow.short_liftoffs = 51, trot.short_liftoffs = 38
# Generation 12, seed 17, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage17/ by default).
parameters:
  phi_1_H: {value: 12.696828670750003, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 18.579705426145633, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -18.49904322322239, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 2.19371107076077, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 54.023808659359986, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 39.189789698450376, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 25.887722969555014, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 49.17883598124388, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.796886040128013, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.6563991638211462, range: [0, 4]}
  G_BFA_L: {value: 949.6657197547933, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 849.8273259836556, range: [0, 1100]}
  l_off_BFA: {value: 0.0003470203235026658, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.3590047577057924, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.7206865705260546, range: [0, 3]}
  C_BFP_s: {value: 0.11776384530737558, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.5710031218759571, range: [0, 1]}
  G_IP_Y: {value: 0.18116734941620463, range: [0, 1]}
  G_BFA_LS: {value: 204.5326034665773, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 84.4565573163727, range: [0, 400]}
  G_VA_Y: {value: 0.2747691899538198, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8962801909902263, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.02137403073219899, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.15128019573964074, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.813179368598577, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 93.83087946515252, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 55.7498267466207, range: [50, 150]}
  l_off_SF: {value: 0.0002991590810630536, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.8682589421957383, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 134.8003255636424, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.993578338295805, range: [0, 7]}
  C_EE: {value: 0.8493152186919805, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.9236975791493173, range: [0, 1]}
  C_WF: {value: 0.31941383476281376, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.13189101985694923, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.037509131369045066, range: [0, 1]}
  G_EF_Y: {value: 0.4196696830487434, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2440872168339742, range: [0, 1]}
  G_EF_L: {value: 155.2576278468053, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 410.0822855935199, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.4428807545981831, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.07795026803858407, range: [0, 1]}
  S0_IP: {value: 0.06388805944624087, range: [0, 0.7]}
  S0_BFA: {value: 0.36868599438616667, range: [0, 0.7]}
  S0_BFP: {value: 0.2624573243044051, range: [0, 0.7]}
  S0_VA: {value: 0.329153936224992, range: [0, 0.7]}
  S0_SF: {value: 0.009733419225457552, range: [0, 0.7]}
  S0_SE: {value: 0.06034105328297183, range: [0, 0.7]}
  S0_EF: {value: 0.3598827330493806, range: [0, 0.7]}
  S0_EE: {value: 0.4187242598632518, range: [0, 0.7]}
  S0_WF: {value: 0.2118542831660123, range: [0, 0.7]}
  S0_WE: {value: 0.03280932508365173, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.22609485354816786, range: [0, 1]}
  G_stance_L: {value: 27.97192726704473, range: [5, 100]}
  G_stance_V: {value: 0.2699577282247135, range: [0, 2]}
  G_stance_Lp: {value: 35.00381741552119, range: [0, 60]}
  G_stance_Vp: {value: 0.4704998373943199, range: [0, 2]}
  G_swing_L: {value: 7.076186451054863, range: [5, 80]}
  G_swing_V: {value: 0.7582748368095922, range: [0, 2]}
  G_tilt_roll: {value: 20.410228886218235, range: [0, 80]}
  G_tilt_pitch: {value: 2.968849768068578, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.18161970673528585, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.03, range: [0.03, 1]}
  lambda_IP: {value: -0.08227694329154264, range: [-0.2, 0]}
  lambda_BFA: {value: 0.09797232195992034, range: [0, 0.2]}
  lambda_VA: {value: 0.12879276120329924, range: [0, 0.2]}
  lambda_BFP: {value: -0.1362035590641774, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.10905614388778605, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.019826817280496293, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.25435012558444, range: [-0.4, 0]}
  lambda_EE: {value: 0.04502586522983927, range: [0, 0.4]}
  lambda_WF: {value: 0.08092485208739136, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.17486193522028176, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.01442979894023343, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09610674198417521, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05380742891357247, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.026348817364041537, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.0338323232470918, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09041610981136326, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.029323479159130184, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.024583313197707825, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.0015855440003968197, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.10358075280618752, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.1889696199234427, range: [0, 1]}
  stance_sweep_H: {value: 0.024834639211052917, range: [0, 0.3]}
  stance_sweep_F: {value: 0.020168813881005464, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 3.2859041556640474, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.013073298439688956, range: [0, 2]}
  swing_min_airborne: {value: 0.02383908355920899, range: [0, 0.16]}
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
