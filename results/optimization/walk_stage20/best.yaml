# Made by: felis optimize configs/optimize/walk_stage20.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage20': CMA-ES, the best candidate evaluated in the whole run.
# cost = 787.1967448368717, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.10801172797279757, slow.phase_error = 0.08641278395352048, trot.phase_error = 0.15268951470747716, walk.steady_speed = 0.1537893627631639, slow.steady_speed = 0.07782820347069784, trot.steady_speed = 0.2584835773804091, speed_order[walk>slow] = -0.0565041084247916, speed_order[trot>walk] = -0.06624687392645423, slow.cycle = 1.3450000000001872, walk.cycle = 0.9249999999994873, trot.cycle = 0.5149999999997146, walk.stride_length = 0.14225516055584778, slow.stride_length = 0.10467893366810316, walk.duty_factor = 0.8396776882467352, slow.duty_factor = 0.8621839399833287, trot.duty_factor = 0.7829952764656849, walk.foot_clearance = 0.005113700688168321, slow.foot_clearance = 0.004813889344454133, trot.foot_clearance = 0.008981070076478552, walk.forward_fraction = 1, slow.forward_fraction = 0.8222222222222222, trot.forward_fraction = 1, walk.short_liftoffs = 44, slow.short_liftoffs = 44, trot.short_liftoffs = 46
# Generation 12, seed 20, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage20/ by default).
parameters:
  phi_1_H: {value: 16.004585767646216, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 18.20532634073347, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -14.574099442024634, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 1.6273568066794972, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 58.465924724089376, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 38.02777693595857, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 24.5538616885361, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 49.87125846484511, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.4561131948145092, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.5967324829046152, range: [0, 4]}
  G_BFA_L: {value: 883.3846914841727, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 895.1932399049987, range: [0, 1100]}
  l_off_BFA: {value: 0.00032233011549466213, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.1893406848108354, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.7327448143632268, range: [0, 3]}
  C_BFP_s: {value: 0.11960009620689306, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.45444724421584487, range: [0, 1]}
  G_IP_Y: {value: 0.1875059701611308, range: [0, 1]}
  G_BFA_LS: {value: 202.38916612041317, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 115.04909871398208, range: [0, 400]}
  G_VA_Y: {value: 0.22714332335799273, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9215453319649998, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.011890619769692851, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.13534277710059336, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.874575043192235, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 94.85746017113274, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50, range: [50, 150]}
  l_off_SF: {value: 3e-04, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.7384107662752597, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 118.76747001539565, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.9111655421881019, range: [0, 7]}
  C_EE: {value: 0.9086470861922449, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.878378877201856, range: [0, 1]}
  C_WF: {value: 0.31907330104676, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.11912579998701864, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.058867762440912914, range: [0, 1]}
  G_EF_Y: {value: 0.3791580686739851, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2769125261619446, range: [0, 1]}
  G_EF_L: {value: 113.68941499401515, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 467.1317300351739, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3535145376074965, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.017683727306618803, range: [0, 1]}
  S0_IP: {value: 0.08019168101046394, range: [0, 0.7]}
  S0_BFA: {value: 0.3290856446876993, range: [0, 0.7]}
  S0_BFP: {value: 0.17523311616043044, range: [0, 0.7]}
  S0_VA: {value: 0.27316847794653454, range: [0, 0.7]}
  S0_SF: {value: 0.03376420576490484, range: [0, 0.7]}
  S0_SE: {value: 0.08629407868553145, range: [0, 0.7]}
  S0_EF: {value: 0.36616354663103584, range: [0, 0.7]}
  S0_EE: {value: 0.4417448874642512, range: [0, 0.7]}
  S0_WF: {value: 0.22837535978473802, range: [0, 0.7]}
  S0_WE: {value: 0.0509314654875622, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.2857692968131247, range: [0, 1]}
  G_stance_L: {value: 34.741084412506495, range: [5, 100]}
  G_stance_V: {value: 0.3738765425329687, range: [0, 2]}
  G_stance_Lp: {value: 35.56649506755201, range: [0, 60]}
  G_stance_Vp: {value: 0.4378641668826074, range: [0, 2]}
  G_swing_L: {value: 7.152880929011204, range: [5, 80]}
  G_swing_V: {value: 0.7740904715974476, range: [0, 2]}
  G_tilt_roll: {value: 21.287307342324002, range: [0, 80]}
  G_tilt_pitch: {value: 2.8591819053063396, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.18473187486161957, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.10650486071586442, range: [0.03, 1]}
  lambda_IP: {value: -0.0862186046929307, range: [-0.2, 0]}
  lambda_BFA: {value: 0.08550583796974011, range: [0, 0.2]}
  lambda_VA: {value: 0.11725145870378652, range: [0, 0.2]}
  lambda_BFP: {value: -0.11278120541779227, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.12771958171043896, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.03149848898638542, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.2717679668389502, range: [-0.4, 0]}
  lambda_EE: {value: 0.047922101472557946, range: [0, 0.4]}
  lambda_WF: {value: 0.08441253825219876, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.18324494101725916, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: 0.01803685271748806, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.10607501833114026, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.06413645034630361, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.012644134526306692, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04228406555167579, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09269657200369592, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.050522765532571304, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.02602363354521669, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.009849589637013628, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07102129296196774, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.11769173881858777, range: [0, 1]}
  stance_sweep_H: {value: 0.06862300678503712, range: [0, 0.3]}
  stance_sweep_F: {value: 0.006982417976262844, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 2.240665940987972, range: [0, 8]}
  G_tilt_pitch_rate: {value: 0.07658869493441307, range: [0, 2]}
  swing_min_airborne: {value: 0.0028065036357370946, range: [0, 0.16]}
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
  stance_sweep_early_stance: restart
