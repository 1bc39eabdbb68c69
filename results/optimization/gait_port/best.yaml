# Made by: felis optimize configs/optimize/gait_port.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'gait_port': CMA-ES, the best candidate evaluated in the whole run.
# cost = 1.444239041494642, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.06401641486211407, slow.phase_error = 0.04843852771544921, trot.phase_error = 0.11121713678229028, walk.steady_speed = 0.039239008237199134, slow.steady_speed = 0.029790476411348125, trot.steady_speed = 0.04867590766754829, speed_order[walk>slow] = -0.0020009127230139756, speed_order[trot>walk] = 0.0003728526289506276
# Generation 24, seed 1, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/gait_port/ by default).
parameters:
  phi_1_H: {value: 15.598791090775089, range: [-10, 25], paper: 0.034}
  phi_2_H: {value: 4.352536758507211, range: [-10, 25], paper: 0.23}
  phi_1_F: {value: -10, range: [-10, 25], paper: 3.934}
  phi_2_F: {value: 14.549299283526391, range: [-10, 25], paper: 0.0143}
  psi_1_H: {value: 17.963519896501996, range: [5, 45], paper: 13.234}
  psi_2_H: {value: 18.95509417269475, range: [5, 45], paper: 29.756}
  psi_1_F: {value: 1, range: [1, 45], paper: 1.32}
  psi_2_F: {value: 38.54168788366981, range: [5, 45], paper: 32.12}
  G_BFA_F: {value: 0.5, range: [0.5, 3.5], paper: 3.455}
  G_IP_F: {value: 3.455, range: [0.5, 3.5]}
  G_BFA_L: {value: 859.9457079446786, range: [300, 1100], paper: 1080}
  G_IP_L: {value: 1080, range: [300, 1100]}
  l_off_BFA: {value: 0.00021504594003229183, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 0.7269852331847505, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0, range: [0, 8.5]}
  C_BFP_s: {value: 0.7660935428302973, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.39072571722553484, range: [0, 1]}
  G_IP_Y: {value: 0.055957220368038796, range: [0, 1]}
  G_BFA_LS: {value: 246.8440223050976, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 0, range: [0, 400]}
  G_VA_Y: {value: 0.428479765796453, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9447675253855365, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.10697580719597073, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.03642330695895548, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.138199955609375, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 94.74974935432995, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.2, range: [50, 150]}
  l_off_SF: {value: 0.00026799005670272787, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 3.2202466467565345, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 155.38862065593182, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 2.224052367060295, range: [0, 7]}
  C_EE: {value: 0.7827316474267995, range: [0, 0.8], paper: 0.73}
  G_WF_F: {value: 0.89427367773941, range: [0, 1]}
  C_WF: {value: 0.3809867856226921, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.07005609727977122, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0, range: [0, 1]}
  G_EF_Y: {value: 0.04855377253251722, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0, range: [0, 1]}
  G_EF_L: {value: 88.53030374315306, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 0, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.46694387005157073, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0, range: [0, 1]}
  S0_IP: {value: 0.04637932376081497, range: [0.01, 0.5]}
  S0_BFA: {value: 0.3693130236307787, range: [0.01, 0.5]}
  S0_BFP: {value: 0.18567885116350785, range: [0.01, 0.5]}
  S0_VA: {value: 0.4369834742476907, range: [0.01, 0.5]}
  S0_SF: {value: 0.13145969559349696, range: [0.01, 0.5]}
  S0_SE: {value: 0.01, range: [0.01, 0.5]}
  S0_EF: {value: 0.13775367223835291, range: [0.01, 0.5]}
  S0_EE: {value: 0.22188636040332413, range: [0.01, 0.5]}
  S0_WF: {value: 0.20616263261584375, range: [0.01, 0.5]}
  S0_WE: {value: 0.04395208627247323, range: [0.01, 0.5]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0}
  G_stance_L: {value: 20, range: [20, 100]}
  G_stance_V: {value: 1.0642168407156414, range: [0, 2]}
  G_stance_Lp: {value: 24.079452606821288, range: [0, 30]}
  G_stance_Vp: {value: 0.9742039269193321, range: [0, 2]}
  G_swing_L: {value: 24.948176712302548, range: [20, 80]}
  G_swing_V: {value: 0.9044287049709634, range: [0, 2]}
  G_tilt_roll: {value: 18.65318443866407, range: [0, 30]}
  G_tilt_pitch: {value: 5.699140577749146, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  lambda_IP: {value: -0.035412229024597584, range: [-0.12, -0.02]}
  lambda_BFA: {value: 0.051701550202300176, range: [0.02, 0.12]}
  lambda_VA: {value: 0.07636214255005941, range: [0.04, 0.12]}
  lambda_BFP: {value: -0.026392784006318636, range: [-0.12, 0]}
  lambda_SF: {value: -0.022370620995453595, range: [-0.12, -0.02]}
  lambda_SE: {value: 0.07198888517650844, range: [0.02, 0.12]}
  lambda_EF: {value: -0.11396580708235494, range: [-0.12, -0.02]}
  lambda_EE: {value: 0.10269665729700653, range: [0.02, 0.12]}
  lambda_WF: {value: 0.042159481028314946, range: [-0.12, 0.12]}
  lambda_WE: {value: -0.06227962257880208, range: [-0.12, 0.12]}
  lambda_stance_IP: {value: -0.03343673256029454, range: [-0.04, 0.04]}
  lambda_stance_BFA: {value: -0.032986801557035865, range: [-0.04, 0.04]}
  lambda_stance_BFP: {value: 0.028945334875319553, range: [-0.04, 0.04]}
  lambda_stance_VA: {value: -0.013673049690063563, range: [-0.04, 0]}
  lambda_stance_SF: {value: -0.01294841334405313, range: [-0.04, 0.04]}
  lambda_stance_SE: {value: 0.031868460347720826, range: [-0.04, 0.04]}
  lambda_stance_EF: {value: -0.0008002554381099664, range: [-0.04, 0.04]}
  lambda_stance_EE: {value: -0.031094200966390373, range: [-0.04, 0]}
  lambda_stance_WF: {value: -0.013750672957382937, range: [-0.04, 0.04]}
  lambda_stance_WE: {value: -0.024174210083042876, range: [-0.04, 0.04]}
  G_tilt_roll_rate: {value: 1.4484675920583392, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.4557356286793669, range: [0, 2]}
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
