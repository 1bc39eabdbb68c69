# Made by: felis optimize configs/optimize/gait_port.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'gait_port': CMA-ES, the best candidate evaluated in the whole run.
# cost = 0.6640191703369764, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.0269189051344223, slow.phase_error = 0.029925539148370817, trot.phase_error = 0.09288583555282859, walk.steady_speed = 0.035840487557335196, slow.steady_speed = 0.02979931721787088, trot.steady_speed = 0.05189205487603816, speed_order[walk>slow] = 0.0014086589650034037, speed_order[trot>walk] = -0.00709144542936916
# Generation 24, seed 1, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/gait_port/ by default).
parameters:
  phi_1_H: {value: 19.161188602647993, range: [-10, 25], paper: 0.034}
  phi_2_H: {value: -4.706675686614633, range: [-10, 25], paper: 0.23}
  phi_1_F: {value: -3.138180401696939, range: [-10, 25], paper: 3.934}
  phi_2_F: {value: 11.458236656399233, range: [-10, 25], paper: 0.0143}
  psi_1_H: {value: 17.85798896603567, range: [5, 45], paper: 13.234}
  psi_2_H: {value: 16.9718412678957, range: [5, 45], paper: 29.756}
  psi_1_F: {value: 9.651173002105793, range: [1, 45], paper: 1.32}
  psi_2_F: {value: 33.15213798914444, range: [5, 45], paper: 32.12}
  G_BFA_F: {value: 0.7316928928606004, range: [0.5, 3.5], paper: 3.455}
  G_IP_F: {value: 3.3311619021093883, range: [0.5, 3.5]}
  G_BFA_L: {value: 874.3307672839998, range: [300, 1100], paper: 1080}
  G_IP_L: {value: 1065.4860536840947, range: [300, 1100]}
  l_off_BFA: {value: 0.0002449571713772805, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 0.5058469736913588, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.39294919102947606, range: [0, 8.5]}
  C_BFP_s: {value: 0.5975254335561215, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.4918114018442487, range: [0, 1]}
  G_IP_Y: {value: 0.063419821899117, range: [0, 1]}
  G_BFA_LS: {value: 315.0031180961608, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 4.924789738693795, range: [0, 400]}
  G_VA_Y: {value: 0.6322911217201728, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.8046432995584292, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.0702755308923087, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.0232583157237604, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.845327961227951, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 86.32529507555842, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 60.52260308906743, range: [50, 150]}
  l_off_SF: {value: 0.00025760016848122043, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.7080837504309385, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 123.94483612666396, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 2.4800121570076032, range: [0, 7]}
  C_EE: {value: 0.7212451834335203, range: [0, 0.8], paper: 0.73}
  G_WF_F: {value: 0.9529912250569947, range: [0, 1]}
  C_WF: {value: 0.36346123313725515, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.08446196696749841, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.15831934781430793, range: [0, 1]}
  G_EF_Y: {value: 0.04898235428105023, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.19133876457057827, range: [0, 1]}
  G_EF_L: {value: 267.2200342736792, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 144.3997519745996, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.39677863842288774, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.0923096933983618, range: [0, 1]}
  S0_IP: {value: 0.03245633483258921, range: [0.01, 0.5]}
  S0_BFA: {value: 0.30690599016438663, range: [0.01, 0.5]}
  S0_BFP: {value: 0.15474037562198423, range: [0.01, 0.5]}
  S0_VA: {value: 0.4572670393009465, range: [0.01, 0.5]}
  S0_SF: {value: 0.1183013438320949, range: [0.01, 0.5]}
  S0_SE: {value: 0.12855957866966766, range: [0.01, 0.5]}
  S0_EF: {value: 0.1033401732024141, range: [0.01, 0.5]}
  S0_EE: {value: 0.1649116737139055, range: [0.01, 0.5]}
  S0_WF: {value: 0.18993633800119797, range: [0.01, 0.5]}
  S0_WE: {value: 0.0889523898697, range: [0.01, 0.5]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0}
  G_stance_L: {value: 23.009176960256344, range: [20, 100]}
  G_stance_V: {value: 0.9056371559818321, range: [0, 2]}
  G_stance_Lp: {value: 24.18061391668772, range: [0, 30]}
  G_stance_Vp: {value: 1.30214231814495, range: [0, 2]}
  G_swing_L: {value: 20.14500881775188, range: [20, 80]}
  G_swing_V: {value: 0.944898166330539, range: [0, 2]}
  G_tilt_roll: {value: 16.81087123272862, range: [0, 30]}
  G_tilt_pitch: {value: 0, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  lambda_IP: {value: -0.0519714440992009, range: [-0.12, -0.02]}
  lambda_BFA: {value: 0.05365093954561341, range: [0.02, 0.12]}
  lambda_VA: {value: 0.08391402504874804, range: [0.04, 0.12]}
  lambda_BFP: {value: -0.016298790695349997, range: [-0.12, 0]}
  lambda_SF: {value: -0.0204242274209256, range: [-0.12, -0.02]}
  lambda_SE: {value: 0.05124243776092293, range: [0.02, 0.12]}
  lambda_EF: {value: -0.10954637588256627, range: [-0.12, -0.02]}
  lambda_EE: {value: 0.09390386104661716, range: [0.02, 0.12]}
  lambda_WF: {value: 0.0791730163251951, range: [-0.12, 0.12]}
  lambda_WE: {value: -0.06481459519748502, range: [-0.12, 0.12]}
  lambda_stance_IP: {value: -0.033929451004507526, range: [-0.04, 0.04]}
  lambda_stance_BFA: {value: -0.037907992925160804, range: [-0.04, 0.04]}
  lambda_stance_BFP: {value: 0.0296966102004212, range: [-0.04, 0.04]}
  lambda_stance_VA: {value: -0.017029454138511903, range: [-0.04, 0]}
  lambda_stance_SF: {value: -0.017349444296318302, range: [-0.04, 0.04]}
  lambda_stance_SE: {value: 0.019131406020665348, range: [-0.04, 0.04]}
  lambda_stance_EF: {value: -0.013887223411574551, range: [-0.04, 0.04]}
  lambda_stance_EE: {value: -0.028568742631244703, range: [-0.04, 0]}
  lambda_stance_WF: {value: -0.02525552163860516, range: [-0.04, 0.04]}
  lambda_stance_WE: {value: -0.038150750627424, range: [-0.04, 0.04]}
  G_tilt_roll_rate: {value: 1.5576047950360377, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.5604896329479003, range: [0, 2]}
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
