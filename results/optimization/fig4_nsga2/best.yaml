# Made by: felis optimize configs/optimize/fig4_nsga2.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'fig4_nsga2': NSGA-II, the compromise solution of the final Pareto front,
# the front member closest to the ideal point once the objectives are normalised to [0, 1]
# over the front.
# F1 = 143191.55041786467, F2 = 1508.7477546927755
# Generation 64, seed 4, population 32.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/fig4_nsga2/ by default).
parameters:
  phi_1_H: {value: 15.53634032187941, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 21.058811697742104, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -13.473896077379152, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: -0.9153525359484722, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 56.51918157535255, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 39.96822959188722, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 26.236382382434194, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 49.32815263259222, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.6804028454824087, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.6634127144280373, range: [0, 4]}
  G_BFA_L: {value: 862.0778838539246, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 847.8914887562623, range: [0, 1100]}
  l_off_BFA: {value: 0.00034133999543766027, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.5895638561031975, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.6424294305821967, range: [0, 3]}
  C_BFP_s: {value: 0.11686921303211648, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.478504212892029, range: [0, 1]}
  G_IP_Y: {value: 0.1394440577071845, range: [0, 1]}
  G_BFA_LS: {value: 192.94848034522724, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 98.85151987173114, range: [0, 400]}
  G_VA_Y: {value: 0.18171005485122438, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9098232138971147, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.011646436358678437, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.08839355727516796, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.070717106308754, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 98.45350501554249, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 59.1792904716097, range: [50, 150]}
  l_off_SF: {value: 0.0002662012273453718, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.3145518569075065, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 139.24520678697155, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.6561569403274508, range: [0, 7]}
  C_EE: {value: 0.9152440770257534, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.912803635340655, range: [0, 1]}
  C_WF: {value: 0.311750812851081, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.11539572707708584, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.0030823064121086804, range: [0, 1]}
  G_EF_Y: {value: 0.2872318940554923, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2782161883886505, range: [0, 1]}
  G_EF_L: {value: 49.84958144736411, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 356.8119768237931, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3335094977140643, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.1009460887768282, range: [0, 1]}
  S0_IP: {value: 0.0035747610080418836, range: [0, 0.7]}
  S0_BFA: {value: 0.35254164616036937, range: [0, 0.7]}
  S0_BFP: {value: 0.19423924788236874, range: [0, 0.7]}
  S0_VA: {value: 0.31725950510804735, range: [0, 0.7]}
  S0_SF: {value: 0.08641690302580823, range: [0, 0.7]}
  S0_SE: {value: 0.03351916960204698, range: [0, 0.7]}
  S0_EF: {value: 0.2486335358416713, range: [0, 0.7]}
  S0_EE: {value: 0.33310972338506123, range: [0, 0.7]}
  S0_WF: {value: 0.21407947188964446, range: [0, 0.7]}
  S0_WE: {value: 0.002625583094319193, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.22234138545988735, range: [0, 1]}
  G_stance_L: {value: 22.102839619398303, range: [5, 100]}
  G_stance_V: {value: 0.33022111597022763, range: [0, 2]}
  G_stance_Lp: {value: 37.66500162112777, range: [0, 60]}
  G_stance_Vp: {value: 0.7062635692282774, range: [0, 2]}
  G_swing_L: {value: 5.112739388805551, range: [5, 80]}
  G_swing_V: {value: 0.8772198402590622, range: [0, 2]}
  G_tilt_roll: {value: 22.960724056432667, range: [0, 30]}
  G_tilt_pitch: {value: 2.0404903660088882, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.15385193089285057, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.05954876532585193, range: [0.03, 1]}
  lambda_IP: {value: -0.05034723248326561, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06637209157060273, range: [0, 0.2]}
  lambda_VA: {value: 0.12472769924292192, range: [0, 0.2]}
  lambda_BFP: {value: -0.1251896594967916, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.0981146463766412, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.03517872066305405, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.26262970322964974, range: [-0.4, 0]}
  lambda_EE: {value: 0.019779188668868367, range: [0, 0.4]}
  lambda_WF: {value: 0.07960590559218195, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.157964842843795, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.04847613337978565, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.06746032796908993, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.043178833656338185, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.009599421386886313, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04939156832379836, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.06551718068904748, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.025118410326222772, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.02927305915700861, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.003524513777374722, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07745474338323831, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.10746699429923512, range: [0, 1]}
  stance_sweep_H: {value: 0.005998061717328446, range: [0, 0.3]}
  stance_sweep_F: {value: 0.019613218937867077, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.861788831202555, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.26316211891065416, range: [0, 2]}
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
