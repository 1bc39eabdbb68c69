# felis optimize 'table1-short' (configs/optimize.yaml): the compromise solution of the final Pareto front,
# the front member closest to the ideal point once F1 and F2 are normalised to [0, 1]
# over the front. F1 = 101089.3751027115, F2 = 380.6323056189449, generation 60, seed 1, population 64.
parameters:
  phi_1_H: {value: -0.2536261089, range: [-2, 10], paper: 0.034}
  phi_2_H: {value: 3.400418496, range: [-2, 10], paper: 0.23}
  phi_1_F: {value: 8.904126088, range: [-2, 10], paper: 3.934}
  phi_2_F: {value: 5.592914424, range: [-2, 10], paper: 0.0143}
  psi_1_H: {value: 38.87874476, range: [5, 45], paper: 13.234}
  psi_2_H: {value: 36.73529238, range: [5, 45], paper: 29.756}
  psi_1_F: {value: 8.391934063, range: [1, 45], paper: 1.32}
  psi_2_F: {value: 44.64693947, range: [5, 45], paper: 32.12}
  G_BFA_F: {value: 2.908132588, range: [0.5, 3.5], paper: 3.455}
  G_IP_F: {value: 3.455}
  G_BFA_L: {value: 910.5265931, range: [300, 1100], paper: 1080}
  G_IP_L: {value: 1080}
  l_off_BFA: {value: 0.0004109249627, range: [0.0002, 0.0006], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 7.810334255, range: [3.5, 8.5], paper: 3.51}
  G_VA_F: {value: 3.51}
  C_BFP_s: {value: 0.7401006328, range: [0.65, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.2132137076, range: [0.1, 1]}
  G_IP_Y: {value: 0.319021998, range: [0.1, 1]}
  G_BFA_LS: {value: 280.6343369, range: [200, 400], paper: 238.2}
  G_IP_LS: {value: 238.2}
  G_VA_Y: {value: 0.6079854129, range: [0.1, 1], paper: 0.836}
  C_VA: {value: 0.4717256879, range: [0.1, 1], paper: 0.161}
  G_BFP_Y: {value: 0.9877854996, range: [0.1, 1], paper: 0.242}
  C_BFP: {value: 0.008777909449, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.6156122221, range: [0.1, 1], paper: 0.379}
  G_SF_F: {value: 5.339021432, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 98.86507383, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.2}
  l_off_SF: {value: -6.893876786e-05, range: [-0.0001, 0.0003], paper: 7.3e-05}
  G_SF_FA: {value: 1.192583686, range: [1, 5], paper: 2.02}
  G_SE_F: {value: 139.7333709, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 6.952}
  C_EE: {value: 0.7096392193, range: [0.4, 0.8], paper: 0.73}
  G_WF_F: {value: 1}
  C_WF: {value: 0.2663791353, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.1061402946, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.009}
  G_EF_Y: {value: 0.8354398215, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.017}
  G_EF_L: {value: 442.3928448, range: [200, 800], paper: 543.8}
  G_EE_L: {value: 543.8}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.6993266342, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.095}
  S0_IP: {value: 0.05}
  S0_BFA: {value: 0.05}
  S0_BFP: {value: 0.05}
  S0_VA: {value: 0.05}
  S0_SF: {value: 0.05}
  S0_SE: {value: 0.05}
  S0_EF: {value: 0.05}
  S0_EE: {value: 0.05}
  S0_WF: {value: 0.05}
  S0_WE: {value: 0.05}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
options:
  stretch_force_combination: product
  interlimb_force_combination: product
  ip_stance_feedback_sign: positive
  ip_stance_offset: l_off_BFA
  se_length_source: SF
  ee_symbols: printed
  ee_swing_offset: printed
  force_measure: body_weight
  length_measure: deviation
  stretch_rectification: none
  pf_IP: Y1
  pf_BFP: Y2
  pf_shoulder: Y1
  pf_elbow: Y2
  pf_wrist: Y2
  shared_table_rows: tied
  stance_threshold_unit: body_weight
