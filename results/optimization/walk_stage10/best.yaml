# Made by: felis optimize configs/optimize/walk_stage10.yaml
# (any --threads, with or without --mpi: the same bytes)
# felis optimize 'walk_stage10': CMA-ES, the best candidate evaluated in the whole run.
# cost = 379.5403953536125, walk.survival = 0, slow.survival = 0, trot.survival = 0, walk.phase_error = 0.058699871952848426, slow.phase_error = 0.07448531617626952, trot.phase_error = 0.19044508086174988, walk.steady_speed = 0.2069706877518636, slow.steady_speed = 0.150237593780208, trot.steady_speed = 0.3306113250257126, speed_order[walk>slow] = -0.019173695526603585, speed_order[trot>walk] = -0.07189796533588311, slow.cycle = 1.374999999999238, walk.cycle = 1.1150000000003724, trot.cycle = 0.5699999999999372, walk.stride_length = 0.230772316843405, slow.stride_length = 0.20657669144767152, walk.duty_factor = 0.714, slow.duty_factor = 0.848, trot.duty_factor = 0.744, walk.foot_clearance = 0.010299772283772386, slow.foot_clearance = 0.005851412240422987, trot.foot_clearance = 0.008301672964105795, walk.forward_fraction = 1, slow.forward_fraction = 0.95, trot.forward_fraction = 1, walk.short_liftoffs = 46, slow.short_liftoffs = 39, trot.short_liftoffs = 7
# Generation 50, seed 10, population 16.
# Wall time and machine: run.yaml in the run's output folder (results/optimization/walk_stage10/ by default).
parameters:
  phi_1_H: {value: 6.378346576308845, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 23.014049550319868, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -17.23227560105565, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 6.53644146588748, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 41.83073467217112, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 26.371809093143664, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 21.070902340544407, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 44.65737231205899, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.1705729030543155, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.8498844769433924, range: [0, 4]}
  G_BFA_L: {value: 907.2541656611061, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 871.8358268618613, range: [0, 1100]}
  l_off_BFA: {value: 0.00028863760925488586, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.6133640586243618, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.5773518402732123, range: [0, 3]}
  C_BFP_s: {value: 0.25030539399498697, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.4670988530948095, range: [0, 1]}
  G_IP_Y: {value: 0.10715995113871088, range: [0, 1]}
  G_BFA_LS: {value: 201.67107327147534, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 142.36395562274978, range: [0, 400]}
  G_VA_Y: {value: 0.2807959661896459, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9487906347353513, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.009080075426458886, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.19074202624794084, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.475098357240155, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 95.5846711805815, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 57.900208260174786, range: [50, 150]}
  l_off_SF: {value: 0.0002737484701740462, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.0871986802008347, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 135.69646386691227, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.6429319702142954, range: [0, 7]}
  C_EE: {value: 0.8486979556706221, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.7888657081290581, range: [0, 1]}
  C_WF: {value: 0.3183895562879851, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.2616833539394001, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.032072352613533923, range: [0, 1]}
  G_EF_Y: {value: 0.4489662555559556, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2520083287773142, range: [0, 1]}
  G_EF_L: {value: 36.18365288742644, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 426.35115843554854, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.4258299109196605, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.25547456406997693, range: [0, 1]}
  S0_IP: {value: 0.09099042911737276, range: [0, 0.7]}
  S0_BFA: {value: 0.30271181354177845, range: [0, 0.7]}
  S0_BFP: {value: 0.20199941783681868, range: [0, 0.7]}
  S0_VA: {value: 0.38274659600844013, range: [0, 0.7]}
  S0_SF: {value: 0.01487713129256035, range: [0, 0.7]}
  S0_SE: {value: 0.07403600553760493, range: [0, 0.7]}
  S0_EF: {value: 0.3204887687800932, range: [0, 0.7]}
  S0_EE: {value: 0.301833837552016, range: [0, 0.7]}
  S0_WF: {value: 0.29973655008164884, range: [0, 0.7]}
  S0_WE: {value: 0.08258904941581861, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.1767749554186083, range: [0, 1]}
  G_stance_L: {value: 15.806233882252267, range: [5, 100]}
  G_stance_V: {value: 0.7234270748862889, range: [0, 2]}
  G_stance_Lp: {value: 29.695233203797784, range: [0, 60]}
  G_stance_Vp: {value: 0.9401253724696259, range: [0, 2]}
  G_swing_L: {value: 5.0915618368187925, range: [5, 80]}
  G_swing_V: {value: 0.48519833869189233, range: [0, 2]}
  G_tilt_roll: {value: 22.137645964434608, range: [0, 30]}
  G_tilt_pitch: {value: 2.3213879951627123, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1788366933126589, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  swing_onset_unload_timeout: {value: 0.07482779384994162, range: [0.03, 1]}
  lambda_IP: {value: -0.07843806070789866, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06375647117429184, range: [0, 0.2]}
  lambda_VA: {value: 0.12509070593813926, range: [0, 0.2]}
  lambda_BFP: {value: -0.10177423598677196, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.09721054683416838, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.0602525645360426, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.16336756503397082, range: [-0.4, 0]}
  lambda_EE: {value: 0.07198581624850493, range: [0, 0.4]}
  lambda_WF: {value: 0.11333776399513121, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.1515272095156407, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.04664899216807299, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.1194519144679073, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.07293689452468108, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.006660491558335172, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.04398536116625183, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.08950002874237126, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.06434872460611764, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.0030021997598578443, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.04368011229375164, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.050779383400413554, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0.1021128115696943, range: [0, 1]}
  stance_sweep_H: {value: 0.008542012173551015, range: [0, 0.3]}
  stance_sweep_F: {value: 0.016363653403193342, range: [0, 0.2]}
  G_tilt_roll_rate: {value: 1.8660428945348422, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.18597875767679273, range: [0, 2]}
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
