# The search space of issue #17's stage 6: stage 5's answer (results/optimization/walk_stage5/
# best.yaml, shipped as configs/params/optimized.yaml until stage 15; made by `felis optimize
# configs/optimize/walk_stage5.yaml --set generations=17`) as the start, with
# ranges on 31 values only, so that a CMA-ES with a wider step (sigma0 0.1) can move them:
#  - the new stance sweep (stance_sweep_H 0.1, stance_sweep_F 0.02 to start; docs/model.md,
#    "Stance sweep") and swing_onset_unload_timeout (0.2 s);
#  - what sets the hind swing and the stance hip and shoulder: the hind PF windows (phi/psi_H),
#    lambda_stance of IP, BFA, SF, SE, G_stance_Lp/Vp, the swing set points of IP and BFA,
#    G_swing_L, G_IP_Y, G_BFP_Y, S0 of IP, BFA, SF, SE;
#  - the second symbols of Table I's shared rows, which shared_table_rows: independent requires
#    free (G_IP_F, G_IP_L, G_VA_F, G_IP_LS, G_SE_L, G_SE_Y, G_EE_Y, G_EE_L, G_WE_Y).
# Ranges: configs/params/walking_space.yaml's. Every other value is stage 5's, fixed.
parameters:
  phi_1_H: {value: 22.413454616990354, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 2.9645949202433166, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -5.059139075825479, paper: 3.934}
  phi_2_F: {value: 10.46516845032414, paper: 0.0143}
  psi_1_H: {value: 23.526021963094806, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 39.9129438085719, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 14.396626135763325, paper: 1.32}
  psi_2_F: {value: 37.113216714403244, paper: 32.12}
  G_BFA_F: {value: 1.0442153352265824, paper: 3.455}
  G_IP_F: {value: 2.051241191115693, range: [0, 4]}
  G_BFA_L: {value: 848.9695688567846, paper: 1080}
  G_IP_L: {value: 938.5960483258247, range: [0, 1100]}
  l_off_BFA: {value: 0.00032191543442513615, paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 1.18839705596625, paper: 3.51}
  G_VA_F: {value: 0.9117593579618921, range: [0, 3]}
  C_BFP_s: {value: 0.37033198745802876, paper: 0.9846}
  G_BFA_Y: {value: 0.42443582994814}
  G_IP_Y: {value: 0.10890859963295858, range: [0, 1]}
  G_BFA_LS: {value: 186.78288249356854, paper: 238.2}
  G_IP_LS: {value: 101.64014249742198, range: [0, 400]}
  G_VA_Y: {value: 0.2790116861725354, paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9033487642934411, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.008483073297873294, paper: 0.199}
  G_BFP_FS: {value: 0.06229178475322139, paper: 0.379}
  G_SF_F: {value: 5.447467715711754, paper: 6.952}
  G_SF_L: {value: 117.24913298439425, paper: 50.2}
  G_SE_L: {value: 54.83675517348357, range: [50.0, 150.0]}
  l_off_SF: {value: 0.000286028096049284, paper: 7.3e-05}
  G_SF_FA: {value: 2.280268144219214, paper: 2.02}
  G_SE_F: {value: 149.2258387845997, paper: 255.199}
  G_EE_F: {value: 0.710862450290726}
  C_EE: {value: 0.931726610993468, paper: 0.73}
  G_WF_F: {value: 0.782367324537216}
  C_WF: {value: 0.3329346068021362, paper: 0.2058}
  G_SF_Y: {value: 0.3852544222462424, paper: 0.009}
  G_SE_Y: {value: 0.0959767926468778, range: [0, 1]}
  G_EF_Y: {value: 0.41972389124637155, paper: 0.017}
  G_EE_Y: {value: 0.2797813597747076, range: [0, 1]}
  G_EF_L: {value: 80.03868443429421, paper: 543.8}
  G_EE_L: {value: 374.2188602090538, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.3581799803761018, paper: 0.095}
  G_WE_Y: {value: 0.2677986498383936, range: [0, 1]}
  S0_IP: {value: 0.11513503065806811, range: [0, 0.7]}
  S0_BFA: {value: 0.33664604821897287, range: [0, 0.7]}
  S0_BFP: {value: 0.18831814276159758}
  S0_VA: {value: 0.37449530852095797}
  S0_SF: {value: 0.005708991759451238, range: [0, 0.7]}
  S0_SE: {value: 0.21697033840476504, range: [0, 0.7]}
  S0_EF: {value: 0.29531578104554657}
  S0_EE: {value: 0.3599299272817927}
  S0_WF: {value: 0.16047542601507583}
  S0_WE: {value: 0.027999708493935578}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0.08056075764446609}
  G_stance_L: {value: 26.064300214671384}
  G_stance_V: {value: 0.7711184272839078}
  G_stance_Lp: {value: 27.627185551614783, range: [0, 60]}
  G_stance_Vp: {value: 0.6763776705709903, range: [0, 2]}
  G_swing_L: {value: 6.439008874245562, range: [5, 80]}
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
  swing_onset_unload_timeout: {value: 0.2, range: [0.03, 0.4]}
  lambda_IP: {value: -0.07950883000692824, range: [-0.2, 0]}
  lambda_BFA: {value: 0.07790932766191525, range: [0, 0.2]}
  lambda_VA: {value: 0.12802753058212182}
  lambda_BFP: {value: -0.11100249465784325}
  lambda_SF: {value: -0.0951187272725605}
  lambda_SE: {value: 0.06390752398958384}
  lambda_EF: {value: -0.1510998922792243}
  lambda_EE: {value: 0.08627541823321974}
  lambda_WF: {value: 0.078174033076504}
  lambda_WE: {value: -0.15130871386163822}
  lambda_stance_IP: {value: -0.03292344947004412, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.11247935744507569, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.11389028801103454}
  lambda_stance_VA: {value: -0.027569106588903665}
  lambda_stance_SF: {value: 0.057752958651007456, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.09213309220716696, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.05756319709491436}
  lambda_stance_EE: {value: 0}
  lambda_stance_WF: {value: -0.049354844985427665}
  lambda_stance_WE: {value: -0.07430250388204479}
  stance_sweep_H: {value: 0.1, range: [0, 0.3]}
  stance_sweep_F: {value: 0.02, range: [0, 0.2]}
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
