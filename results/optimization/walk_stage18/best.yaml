# Made by: felis optimize configs/optimize/walk_stage18.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage18': CMA-ES, the best candidate evaluated in the whole run.
# cost = 684.6368513529825, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.07770971446272812, slow.phase_error = 0.01757424409838393, trot.phase_error = 0.048830047607402394, walk.steady_speed = 0.14174635061901156, slow.steady_speed = 0.13790004105895656, trot.steady_speed = 0.18868167886757858, speed_order[walk>slow] = 0.030628700704684153, speed_order[trot>walk] = -0.011498740593814144, slow.cycle = 1.289999999999285, walk.cycle = 1.0950000000013382, trot.cycle = 0.6050000000007394, walk.stride_length = 0.15521225392800733, slow.stride_length = 0.17789105296595537, walk.duty_factor = 0.8702417338149486, slow.duty_factor = 0.8263406501806058, trot.duty_factor = 0.7552097804945819, walk.foot_clearance = 0.006811395328616894, slow.foot_clearance = 0.009565494175787287, trot.foot_clearance = 0.009537614868153929, walk.forward_fraction = 1, slow.forward_fraction = 0.9888888888888889, trot.forward_fraction = 1, walk.short_liftoffs = 67, slow.short_liftoffs = 26, trot.short_liftoffs = 24
# Generation 12, seed 18, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage18/ by default).
parameters:
  phi_1_H: {value: 14.16011502693303, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 21.29767961648203, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -16.518431988919993, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: -1.9467233356724358, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 56.619647456624406, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 39.61250052619997, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 22.528366081768517, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 52.135698250743765, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.9251883099632785, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.8721212663117668, range: [0, 4]}
  G_BFA_L: {value: 908.8822883170877, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 886.7212771253166, range: [0, 1100]}
  l_off_BFA: {value: 0.0003262739610242256, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.0311587269939178, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.7419442106138497, range: [0, 3]}
  C_BFP_s: {value: 0.12950693182674405, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.5054195154342354, range: [0, 1]}
  G_IP_Y: {value: 0.0823675767348053, range: [0, 1]}
  G_BFA_LS: {value: 199.63013178170135, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 116.92026367316117, range: [0, 400]}
  G_VA_Y: {value: 0.24574870260509882, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9340805163728629, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.007187223601267278, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.18880947586351085, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 6.114543130807077, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 104.72806435192413, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 57.832584282655695, range: [50, 150]}
  l_off_SF: {value: 0.00029104972915462756, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.4970449581328045, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 130.4893278545534, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.5997108094055016, range: [0, 7]}
  C_EE: {value: 0.9698134177320096, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.9052924471080471, range: [0, 1]}
  C_WF: {value: 0.31600201043377707, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.1414740527167423, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.040150739746861584, range: [0, 1]}
  G_EF_Y: {value: 0.38626239387319705, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2691996589490665, range: [0, 1]}
  G_EF_L: {value: 112.4831397912696, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 398.2066990818858, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.35533129316174983, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.042274996170904425, range: [0, 1]}
  S0_IP: {value: 0.021709127217952984, range: [0, 0.7]}
  S0_BFA: {value: 0.3590977891223918, range: [0, 0.7]}
  S0_BFP: {value: 0.22861631018370368, range: [0, 0.7]}
  S0_VA: {value: 0.2941465153764063, range: [0, 0.7]}
  S0_SF: {value: 0.09617050709798143, range: [0, 0.7]}
  S0_SE: {value: 0.06561611799560474, range: [0, 0.7]}
  S0_EF: {value: 0.3533719604021243, range: [0, 0.7]}
  S0_EE: {value: 0.40557166147714446, range: [0, 0.7]}
  S0_WF: {value: 0.1966598507104891, range: [0, 0.7]}
  S0_WE: {value: 0.08130003661092157, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.3015868876806849, range: [0, 1]}
  G_stance_L: {value: 35.52249699223841, range: [5, 100]}
  G_stance_V: {value: 0.36482645321237084, range: [0, 2]}
  G_stance_Lp: {value: 37.398065463534024, range: [0, 60]}
  G_stance_Vp: {value: 0.3669190365668565, range: [0, 2]}
  G_swing_L: {value: 5.368513093324941, range: [5, 80]}
  G_swing_V: {value: 0.823261438551336, range: [0, 2]}
  G_tilt_roll: {value: 18.093115689357262, range: [0, 80]}
  G_tilt_pitch: {value: 2.137587447976762, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1686833944997529, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.053173815633383595, range: [0.03, 1]}
  lambda_IP: {value: -0.07342581985301336, range: [-0.2, 0]}
  lambda_BFA: {value: 0.10162684957574121, range: [0, 0.2]}
  lambda_VA: {value: 0.12776640440733725, range: [0, 0.25]}
  lambda_BFP: {value: -0.1328993794546127, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.1268465886697076, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.019688731181388797, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.2566684000284193, range: [-0.4, 0]}
  lambda_EE: {value: 0.04346489987252992, range: [0, 0.4]}
  lambda_WF: {value: 0.07027885207077333, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.18826151699644467, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.0543390114962321, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.09827836499704644, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.05633959678311064, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.019274229132393093, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.035868889963783596, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08931857278298838, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.02239588657244488, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.03270316197889379, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.018311989067435155, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.08695209379100298, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.15837169028225365, range: [0, 1]}
  stance_sweep_H: {value: 0.010686142464444505, range: [0, 0.3]}
  stance_sweep_F: {value: 0.0019232654680506503, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.5533835876019761, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.08263109909145219, range: [0, 2]}
  swing_min_airborne: {value: 0.005318775762876704, range: [0, 0.16]}
  G_VA_Fleg: {value: 0.35506385287351505, range: [0, 2]}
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
