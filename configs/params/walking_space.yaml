# The search space of issue #17 ("The cat walks like a cat"): configs/params/optimized.yaml's
# values with wider ranges, where the physiology allows and the parameter-only probe of
# 2026-12-15 found the old bounds binding (lambda_stance_*, S0_*, G_stance_L/Lp, phi/psi, the
# period); the gains that had no range (G_IP_F, G_IP_L, G_VA_F, G_IP_LS, G_EE_Y, G_EE_L, G_WE_Y,
# G_SE_Y) are free. Used by configs/optimize/walk_*.yaml as `parameters` (the ranges) with
# `start_from` for the start values. Options: the stance stretch from the standing fibre length
# and the CPG swing gated on unloading (docs/model.md, "Structural options of issue 17"); from
# stage 3 on, eq 25 read as excitatory, G_SE_L free, and C_EE, lambda_EF/WF/WE widened where
# stage 2's answer sat on its bound (stages 1 and 2 were made with this file at commit 692af17);
# from stage 4 on (stage 3 was made at d4f11da), the 10 ms velocity filter and the 0.2 s swing-onset
# delay that the forefoot diagnosis recommends, the elbow's swing set points widened to +-0.4 and
# G_EE_Fplus free; from stage 7 on (stages 4 and 5 were made with this file at 3f64d89), the
# stance sweep (stance_sweep_H/F, from 0) and the unload timeout free (stage 7: from 0.4 s; from
# stage 8 on from 1 s, longer than every burst); stage 7 (made at abca15c) also read the forelimbs' own load as F^A
# (forelimb_force_A: own); from stage 8 on that reading is a free share instead
# (forelimb_own_load_A, from 0: the other forelimb's load), so the search starts at stage 5's set
# (docs/model.md, "Stance sweep, unload timeout, own-load forelimbs, PF onset").
#
# Format: under `parameters`, one entry per field of felis::reflex::ControllerParams:
#   name: {value: V, range: [LO, HI], paper: P}
parameters:
  # --- Pattern formation (eq 1) ---
  phi_1_H: {value: 15.987349872183525, range: [-20, 30], paper: 0.034}      # Table I, phi_1^(H)
  phi_2_H: {value: -0.2687697630059418, range: [-20, 30], paper: 0.230}      # Table I, phi_2^(H)
  phi_1_F: {value: -8.298996834758624, range: [-20, 30], paper: 3.934}      # Table I, phi_1^(F)
  phi_2_F: {value: 12.175140996024709, range: [-20, 30], paper: 0.0143}    # Table I, phi_2^(F)
  psi_1_H: {value: 15.006141854897077, range: [1, 60], paper: 13.234}     # Table I, psi_1^(H)
  psi_2_H: {value: 20.677213222863564, range: [1, 60], paper: 29.756}     # Table I, psi_2^(H)
  psi_1_F: {value: 1.0, range: [0.5, 60], paper: 1.320}       # Table I, psi_1^(F); printed range 5-45 widened to hold 1.32
  psi_2_F: {value: 35.314209626588195, range: [1, 60], paper: 32.120}     # Table I, psi_2^(F)

  # --- Hindlimb stance, eqs 8-11 ---
  G_BFA_F: {value: 0.5, range: [0, 4], paper: 3.455}        # Table I force-gain row printed "G_BFA^L, G_IP^L" = G_BFA^F (eq 8)
  G_IP_F: {value: 3.455, range: [0, 4]}                                          # G_IP^f (eq 9): same row, tied to G_BFA_F
  G_BFA_L: {value: 925.7883245096948, range: [0, 1100], paper: 1080.0} # Table I, G_BFA^L (eq 8)
  G_IP_L: {value: 1080.0, range: [0, 1100]}                                         # G_IP^L (eq 9): same row, tied to G_BFA_L
  l_off_BFA: {value: 0.00020463341183338347, range: [0.0002, 0.0006], paper: 0.000247}  # Table I, l_off,BFA (eqs 8, 9, 12)
  l_off_IP: {value: 0.000247}                                     # not in Table I (eq 13): = l_off_BFA, as eq 9 prints l_off,BFA for IP
  G_BFP_F: {value: 0.5132361979088151, range: [0, 8.5], paper: 3.51}          # Table I, G_BFP^F (eq 10)
  G_VA_F: {value: 0, range: [0, 3]}                                           # G_VA^F (eq 11): same row, tied to G_BFP_F
  C_BFP_s: {value: 0.6855759313361005, range: [0.0, 1.35], paper: 0.9846}    # Table I "C_BFP^SE" = C_BFP^s (eq 10)

  # --- Hindlimb swing, eqs 12-15 ---
  G_BFA_Y: {value: 0.4246747983260462, range: [0, 1]}                       # not in Table I (eq 12): one of the 2 missing rows; mid-range
  G_IP_Y: {value: 0.00904378628684134, range: [0, 1]}                        # not in Table I (eq 13): one of the 2 missing rows; mid-range
  G_BFA_LS: {value: 252.27700022585807, range: [0, 400], paper: 238.2}   # Table I, G_BFA^{L,S} (eq 12)
  G_IP_LS: {value: 0, range: [0, 400]}                                         # G_IP^{L,S} (eq 13): same row, tied to G_BFA_LS
  G_VA_Y: {value: 0.43950216429173744, range: [0, 1], paper: 0.836}         # Table I, G_VA^Y (eq 14)
  C_VA: {value: 0.0, paper: 0.161}           # Table I, C_VA (eq 14)
  G_BFP_Y: {value: 0.9319022310217979, range: [0, 1], paper: 0.242}        # Table I, G_BFP^Y (eq 15)
  C_BFP: {value: 0.08453307948421059, range: [0.0, 0.2], paper: 0.199}          # Table I, C_BFP (eq 15)
  G_BFP_FS: {value: 0.04151574562869814, range: [0, 1], paper: 0.379}       # Table I 2nd "G_BFP^F" = swing force gain of eq 15

  # --- Forelimb stance, eqs 16-21 ---
  G_SF_F: {value: 6.2499301674068075, range: [3.0, 7.0], paper: 6.952}         # Table I, G_SF^F (eq 16; also eq 18 as printed)
  G_SF_L: {value: 95.37111142088244, range: [50.0, 150.0], paper: 50.2}        # Table I, G_SF^L (eqs 16, 22)
  G_SE_L: {value: 50.2, range: [50.0, 150.0]}                     # G_SE^L (eqs 17, 23): the G_SF_L row's range (independent)
  l_off_SF: {value: 0.0003, range: [-0.0001, 0.0003], paper: 0.000073}  # Table I, l_off,SF (eqs 16, 17, 22, 23)
  G_SF_FA: {value: 3.250977636414053, range: [0, 5], paper: 2.02}          # Table I "G_SE^{F,A}" = G_SF^{F,A} of eq 16
  G_SE_F: {value: 142.3294305852482, range: [100.0, 300.0], paper: 255.199} # Table I, G_SE^F (eq 17)
  G_EE_F: {value: 2.5877587853934263, range: [0.0, 7.0]}                                          # not in Table I: EE force gain of eq 18 with ee_symbols: own (= G_SF_F)
  C_EE: {value: 0.7547993113672851, range: [0.0, 1.0], paper: 0.73}             # Table I, C_EE (eq 18)
  G_WF_F: {value: 0.8217741032101128, range: [0.0, 1.0]}                                            # not in Table I: G_WF^F of eq 20 (WE on F^A); our choice, fixed
  C_WF: {value: 0.39651313860008, range: [0.2, 0.4], paper: 0.2058}         # Table I, C_WF (eq 21)

  # --- Forelimb swing, eqs 22-27 ---
  G_SF_Y: {value: 0.0, range: [0, 1], paper: 0.009}         # Table I "G_SF^Y, G_SE^Y" (eq 22)
  G_SE_Y: {value: 0, range: [0, 1]}                                          # G_SE^Y (eq 23): same row, tied to G_SF_Y
  G_EF_Y: {value: 0.07102196876732655, range: [0, 1], paper: 0.017}         # Table I 1st "G_EF^Y, G_EE^Y" (eq 25)
  G_EE_Y: {value: 0, range: [0, 1]}                                          # G_EE^Y (eq 24): same row, tied to G_EF_Y
  G_EF_L: {value: 135.43236310163715, range: [0, 800], paper: 543.8}     # Table I "G_EF^L, G_EE^L" (eq 25)
  G_EE_L: {value: 0, range: [0, 800]}                                          # G_EE^L (eq 24): same row, tied to G_EF_L
  l_off_EF: {value: 0.0}                                          # not in Table I (eqs 24-25): 0 = stretch counted from l_opt
  G_WF_Y: {value: 0.4179849043252934, range: [0, 1], paper: 0.095}         # Table I 2nd "G_EF^Y, G_EE^Y" read as G_WF^Y (eq 27)
  G_WE_Y: {value: 0, range: [0, 1]}                                          # G_WE^Y (eq 26): same row, tied to G_WF_Y

  # --- Baseline stimulations S_0 (not in Table I): a small tonic tone, 5x the floor of 0.01 ---
  S0_IP: {value: 0.029129601633504226, range: [0, 0.7]}    # our baseline; the reflex terms carry the phase-specific activity
  S0_BFA: {value: 0.31648860779660576, range: [0, 0.7]}   # our baseline
  S0_BFP: {value: 0.1883979774222845, range: [0, 0.7]}   # our baseline
  S0_VA: {value: 0.4501642608952422, range: [0, 0.7]}    # our baseline
  S0_SF: {value: 0.1284070087947786, range: [0, 0.7]}    # our baseline
  S0_SE: {value: 0.03649408320807761, range: [0, 0.7]}    # our baseline; also EE's baseline in eqs 18, 24 as printed
  S0_EF: {value: 0.12803426920142452, range: [0, 0.7]}    # our baseline
  S0_EE: {value: 0.23564456312519344, range: [0, 0.7]}    # our baseline; used only with ee_symbols: own
  S0_WF: {value: 0.19995928427854245, range: [0, 0.7]}    # our baseline
  S0_WE: {value: 0.04355748067646188, range: [0, 0.7]}    # our baseline

  # --- Support feedback (ours, not in the paper; 0 = the laws as printed; docs/model.md) ---
  G_VA_Fplus: {value: 0.0}      # VA own-force feedback in stance, + G F_VA/F_max (III-B-1 text: "F+")
  G_EE_Fplus: {value: 0.0, range: [0, 1]}      # EE own-force feedback in stance, + G F_EE/F_max (free from stage 4)
  G_stance_L: {value: 22.416379759814856, range: [5, 100]}      # stance stretch reflex of the knee/elbow/wrist muscles, + G (l_CE/l_opt - 1)
  G_stance_V: {value: 0.9799992478919539, range: [0, 2]}      # s; their velocity reflex, + G v_CE/l_opt
  G_stance_Lp: {value: 23.141968528520962, range: [0, 60]}     # the same stretch reflex for the hip and shoulder muscles
  G_stance_Vp: {value: 1.0302965310512457, range: [0, 2]}     # s; and their velocity reflex
  G_swing_L: {value: 20.0, range: [5, 80]}       # swing laws: stretch reflex of every muscle, + G (l_CE/l_opt - 1)
  G_swing_V: {value: 0.7931953217148121, range: [0, 2]}       # s; swing laws: velocity reflex, + G v_CE/l_opt
  G_tilt_roll: {value: 18.376594712687773, range: [0, 30]}     # 1/rad; vestibular reflex: VA/EE + G x roll that lowers the leg's side
  G_tilt_pitch: {value: 4.017318145495244, range: [0, 30]}    # 1/rad; VA/EE + G x pitch that lowers the leg's girdle
  swing_onset_rg: {value: 0.3}  # RG output that starts a swing with options.swing_onset: cpg
  swing_onset_unload: {value: 0.1, range: [0.03, 0.3]}  # body weight; the CPG swing waits for the foot to unload below this

  # --- Sensing (not in the paper) ---
  stance_F_on: {value: 0.05}    # stance when the foot force exceeds 5 % of body weight
  stance_F_off: {value: 0.02}   # swing when it drops below 2 % of body weight (hysteresis)
  force_delay: {value: 0.0}     # s; no neural delay (the paper names none; Geyer uses 5-20 ms)
  length_delay: {value: 0.0}    # s; no neural delay
  velocity_filter_tau: {value: 0.01}  # s; from stage 4: a 10 ms low-pass on the fibre-velocity afferents (results/diagnosis/issue17_forefeet)
  swing_onset_delay: {value: 0.2}     # s; from stage 4: no CPG swing in the first 0.2 s after the drop
  swing_onset_unload_timeout: {value: 1.0, range: [0.03, 1.0]}  # s; from stage 8 (stage 7: from 0.4 in [0.03, 0.4]): the longest wait for the unload; 1 s outlasts every burst
  lambda_IP: {value: -0.04870252041427488, range: [-0.2, 0]}
  lambda_BFA: {value: 0.05574007323581391, range: [0, 0.2]}
  lambda_VA: {value: 0.07685669117573107, range: [0, 0.2]}
  lambda_BFP: {value: -0.030279045213917333, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.020000000000000004, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.07058804409770732, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.12, range: [-0.4, 0]}
  lambda_EE: {value: 0.10183620134821952, range: [0, 0.4]}
  lambda_WF: {value: 0.04338092038608149, range: [-0.2, 0.2]}
  lambda_WE: {value: -0.06469638078881261, range: [-0.2, 0.2]}
  lambda_stance_IP: {value: -0.02862968108531635, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.04, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.02955736348376469, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.013402830884346677, range: [-0.15, 0]}
  lambda_stance_SF: {value: -0.013717085561888269, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.03574225234427287, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.008949140591511438, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.027595012731436927, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.023018929891010287, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.03245166840654173, range: [-0.15, 0.15]}
  forelimb_own_load_A: {value: 0, range: [0, 1]}  # from stage 8: the forelimb's own load's share in its F^A
  stance_sweep_H: {value: 0, range: [0, 0.3]}  # l_opt; from stage 7: the hip's stance set points sweep through the RG extensor phase
  stance_sweep_F: {value: 0, range: [0, 0.2]}  # l_opt; the shoulder's
  G_tilt_roll_rate: {value: 1.4900196716750398, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.2779490306879303, range: [0, 2]}

options:
  stretch_force_combination: product     # eqs 8, 9, 16, 17: "G^F F . G^l (l - l_off)" as printed (product | sum)
  interlimb_force_combination: product   # eqs 10-11: F^A F^B as printed (product | sum)
  ip_stance_feedback_sign: negative      # eq 9 prints +; text says "negative force feedback" (positive | negative)
  ip_stance_offset: l_off_BFA            # eq 9 prints l_off,BFA for IP (l_off_BFA | l_off_IP)
  se_length_source: SF                   # eqs 17, 23 print SF's fibre length for SE (SF | SE)
  ee_symbols: own                    # eqs 18, 24 print S_0,SE and G_SF^F for EE (printed | own)
  ee_swing_offset: printed               # eq 24 (l_EE - (-l_off,EF)) = l_EE + l_off_EF (printed | minus)
  force_measure: body_weight             # F / (m g) (body_weight | newton | leg_share)
  length_measure: deviation              # l = l_CE - l_opt in m: l_off of 0.2-0.6 mm is a small stretch (deviation | absolute | normalised_deviation)
  stretch_rectification: none            # (l - l_off) signed, as printed (none | positive_part)
  pf_IP: Y1                              # hindlimb Y_IP = PF_1 (Y1 | Y2)
  pf_BFP: Y2                             # hindlimb Y_BFP = PF_2 (Y2 | Y1)
  pf_shoulder: Y1                        # forelimb Y_SF = Y_SE = PF_1: proximal joint on PF_1, as IP (Y1 | Y2)
  pf_elbow: Y2                           # forelimb Y_EF = Y_EE = PF_2 (Y2 | Y1)
  pf_wrist: Y2                           # forelimb Y_WF = Y_WE = PF_2 (Y2 | Y1)
  shared_table_rows: independent                # one parameter per two-symbol Table I row (tied | independent)
  stance_threshold_unit: body_weight     # unit of stance_F_on / stance_F_off (body_weight | newton)
  swing_onset: cpg                      # what ends stance: the foot unloading, as printed, or also the RG flexor burst (load | cpg)
  swing_posture: held
  swing_end: burst
  stretch_reference: standing            # eqs 8, 9, 16, 17 measured from the standing fibre length (issue 17)
  swing_onset_gate: unload               # a CPG swing starts only once the foot has unloaded (issue 17)
  ef_swing_drive: excitatory             # eq 25's Y term excites EF, so the elbow flexor lifts the paw (stage 3)
