# Start of issue 17's stage 10 (configs/optimize/walk_stage10.yaml): stage 9's start
# (configs/optimize/start/stage9.yaml: stage 5's answer with the hindlimb PF windows exchanged) with
# swing_onset_unload_timeout 0.05 s: a requested swing waits at most 50 ms for its foot to unload.
# One at a time on this set, the walk's CPG input at a 1.0 s period gave 0.154 / 0.175 / 0.183 /
# 0.191 m/s with timeouts 0.02 / 0.05 / 0.1 / 0.2 s, and at 1.1 s 0.213 m/s (stride 0.234 m).
parameters:
  phi_1_H: {value: 2.9645949202433166, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 22.413454616990354, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -5.059139075825479, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 10.46516845032414, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 39.9129438085719, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 23.526021963094806, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 14.396626135763325, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 37.113216714403244, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 1.0442153352265824, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 2.051241191115693, range: [0, 4]}
  G_BFA_L: {value: 848.9695688567846, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 938.5960483258247, range: [0, 1100]}
  l_off_BFA: {value: 0.00032191543442513615, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.18839705596625, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.9117593579618921, range: [0, 3]}
  C_BFP_s: {value: 0.37033198745802876, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.42443582994814, range: [0, 1]}
  G_IP_Y: {value: 0.10890859963295858, range: [0, 1]}
  G_BFA_LS: {value: 186.78288249356854, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 101.64014249742198, range: [0, 400]}
  G_VA_Y: {value: 0.2790116861725354, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9033487642934411, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.008483073297873294, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.06229178475322139, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.447467715711754, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 117.24913298439425, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 54.83675517348357, range: [50, 150]}
  l_off_SF: {value: 0.000286028096049284, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.280268144219214, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 149.2258387845997, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 0.710862450290726, range: [0, 7]}
  C_EE: {value: 0.931726610993468, range: [0, 1], paper: 0.73}
  G_WF_F: {value: 0.782367324537216, range: [0, 1]}
  C_WF: {value: 0.3329346068021362, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.3852544222462424, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.0959767926468778, range: [0, 1]}
  G_EF_Y: {value: 0.41972389124637155, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.2797813597747076, range: [0, 1]}
  G_EF_L: {value: 80.03868443429421, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 374.2188602090538, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3581799803761018, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.2677986498383936, range: [0, 1]}
  S0_IP: {value: 0.11513503065806811, range: [0, 0.7]}
  S0_BFA: {value: 0.33664604821897287, range: [0, 0.7]}
  S0_BFP: {value: 0.18831814276159758, range: [0, 0.7]}
  S0_VA: {value: 0.37449530852095797, range: [0, 0.7]}
  S0_SF: {value: 0.005708991759451238, range: [0, 0.7]}
  S0_SE: {value: 0.21697033840476504, range: [0, 0.7]}
  S0_EF: {value: 0.29531578104554657, range: [0, 0.7]}
  S0_EE: {value: 0.3599299272817927, range: [0, 0.7]}
  S0_WF: {value: 0.16047542601507583, range: [0, 0.7]}
  S0_WE: {value: 0.027999708493935578, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.08056075764446609, range: [0, 1]}
  G_stance_L: {value: 26.064300214671384, range: [5, 100]}
  G_stance_V: {value: 0.7711184272839078, range: [0, 2]}
  G_stance_Lp: {value: 27.627185551614783, range: [0, 60]}
  G_stance_Vp: {value: 0.6763776705709903, range: [0, 2]}
  G_swing_L: {value: 6.439008874245562, range: [5, 80]}
  G_swing_V: {value: 0.6830802481125141, range: [0, 2]}
  G_tilt_roll: {value: 25.065771531665614, range: [0, 30]}
  G_tilt_pitch: {value: 0.12821439147105007, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.1444847344452108, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  velocity_filter_tau: {value: 0.01}
  swing_onset_delay: {value: 0.2}
  lambda_IP: {value: -0.07950883000692824, range: [-0.2, 0]}
  lambda_BFA: {value: 0.07790932766191525, range: [0, 0.2]}
  lambda_VA: {value: 0.12802753058212182, range: [0, 0.2]}
  lambda_BFP: {value: -0.11100249465784325, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.0951187272725605, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.06390752398958384, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.1510998922792243, range: [-0.4, 0]}
  lambda_EE: {value: 0.08627541823321974, range: [0, 0.4]}
  lambda_WF: {value: 0.078174033076504, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.15130871386163822, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.03292344947004412, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.11247935744507569, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.11389028801103454, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.027569106588903665, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.057752958651007456, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09213309220716696, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05756319709491436, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: 0, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.049354844985427665, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.07430250388204479, range: [-0.15, 0.15]}
  G_tilt_roll_rate: {value: 1.8359066363170702, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.13298016529423684, range: [0, 2]}
  swing_onset_unload_timeout: {value: 0.05, range: [0.03, 1.0]}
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
