# Walking study, part 3: the lowest-F1 set of round 2 (optimize_round2.yaml); round 3's start.
#
# Format: under `parameters`, one entry per field of felis::reflex::ControllerParams
# (engine/reflex/controller_params.hpp; names from controller_parameter_table()):
#   name: {value: V, range: [LO, HI], paper: P}
#     value  the value used (here: the paper's optimised value where Table I prints one)
#     range  present = free for the optimiser, with its search interval; absent = fixed
#     paper  the value printed in Table I ("optimized value" column), kept even when it lies
#            outside the printed range
# Under `options`, one entry per interpretation option (controller_option_table()), first
# choice listed in the comment = as printed.
# Units: PF parameters phi/psi are dimensionless (eq 1: mu = (30 - phi)/30, w = psi/50).
# Gains are per signal unit: force signals F per body weight (options.force_measure), length
# signals l in metres of l_CE - l_opt (options.length_measure), l_off in the same unit as l.
# Stimulations S are dimensionless in [0.01, 1]. Delays in seconds.
#
# Table I resolution (full reasoning: docs/model.md (Reflex laws)):
#  - Rows printing two symbols with one value are ONE parameter (options.shared_table_rows: tied):
#    the second symbol carries no range and copies the first at run time.
#  - The 0.5-3.5 row printed "G_BFA^L, G_IP^L" in the force-gain block is G_BFA^F, G_IP^F (eqs 8-9).
#  - "G_SE^{F,A}" (1-5) appears in no equation; eq 16 has G_SF^{F,A} F^A: it is that gain.
#  - "C_BFP^SE" is C_BFP^s of eq 10.
#  - "G_BFP^F" is printed twice: 3.5-8.5 (with G_VA^F) is the stance interlimb gain of eqs 10-11;
#    0.1-1.0 (in the PF-gain block) is the swing local-force gain of eq 15 -> G_BFP_FS.
#  - "G_EF^Y, G_EE^Y" is printed twice: the first (0.017) is the elbow, the second (0.095) the
#    wrist pair G_WF^Y, G_WE^Y (the block otherwise follows shoulder, elbow, wrist).
#  - G_BFA^y and G_IP^y (eqs 12-13) have no row. The paper counts 32 parameters (8 PF + 24 reflex)
#    while Table I has 30 rows (8 PF + 22 reflex): the two missing reflex rows are taken to be these
#    two, free in the range of their block (0.1-1.0), value = mid-range 0.55 (our choice).
#    Free parameters below: 8 + 24 = 32.
#  - psi_1^(F) = 1.32 lies outside its printed range 5-45: value kept, range widened to [1.0, 45.0].
parameters:
  # --- Pattern formation (eq 1) ---
  phi_1_H: {value: 7.327025199897765, range: [-10, 25], paper: 0.034}      # Table I, phi_1^(H)
  phi_2_H: {value: 22.066212909312927, range: [-10, 25], paper: 0.230}      # Table I, phi_2^(H)
  phi_1_F: {value: -7.639376113587339, range: [-10, 25], paper: 3.934}      # Table I, phi_1^(F)
  phi_2_F: {value: 11.736439439059428, range: [-10, 25], paper: 0.0143}    # Table I, phi_2^(F)
  psi_1_H: {value: 11.81430035371535, range: [5.0, 45.0], paper: 13.234}     # Table I, psi_1^(H)
  psi_2_H: {value: 17.578882039027384, range: [5.0, 45.0], paper: 29.756}     # Table I, psi_2^(H)
  psi_1_F: {value: 28.544045343268625, range: [1.0, 45.0], paper: 1.320}       # Table I, psi_1^(F); printed range 5-45 widened to hold 1.32
  psi_2_F: {value: 25.548853477850734, range: [5.0, 45.0], paper: 32.120}     # Table I, psi_2^(F)

  # --- Hindlimb stance, eqs 8-11 ---
  G_BFA_F: {value: 2.9237226218631203, range: [0.5, 3.5], paper: 3.455}        # Table I force-gain row printed "G_BFA^L, G_IP^L" = G_BFA^F (eq 8)
  G_IP_F: {value: 3.455, range: [0.5, 3.5]}                                          # G_IP^f (eq 9): same row, tied to G_BFA_F
  G_BFA_L: {value: 1055.5624488815072, range: [300.0, 1100.0], paper: 1080.0} # Table I, G_BFA^L (eq 8)
  G_IP_L: {value: 1080.0, range: [300.0, 1100.0]}                                         # G_IP^L (eq 9): same row, tied to G_BFA_L
  l_off_BFA: {value: 0.00023516378330715963, range: [0.0002, 0.0006], paper: 0.000247}  # Table I, l_off,BFA (eqs 8, 9, 12)
  l_off_IP: {value: 0.000247}                                     # not in Table I (eq 13): = l_off_BFA, as eq 9 prints l_off,BFA for IP
  G_BFP_F: {value: 0.2012971951536836, range: [0, 8.5], paper: 3.51}          # Table I, G_BFP^F (eq 10)
  G_VA_F: {value: 0, range: [0, 8.5]}                                           # G_VA^F (eq 11): same row, tied to G_BFP_F
  C_BFP_s: {value: 0.17040633781662431, range: [0.0, 1.35], paper: 0.9846}    # Table I "C_BFP^SE" = C_BFP^s (eq 10)

  # --- Hindlimb swing, eqs 12-15 ---
  G_BFA_Y: {value: 0.2621451172213049, range: [0, 1]}                       # not in Table I (eq 12): one of the 2 missing rows; mid-range
  G_IP_Y: {value: 0.13837384484687604, range: [0, 1]}                        # not in Table I (eq 13): one of the 2 missing rows; mid-range
  G_BFA_LS: {value: 4.05134574673626, range: [0, 400], paper: 238.2}   # Table I, G_BFA^{L,S} (eq 12)
  G_IP_LS: {value: 0, range: [0, 400]}                                         # G_IP^{L,S} (eq 13): same row, tied to G_BFA_LS
  G_VA_Y: {value: 0.17752886780182292, range: [0, 1], paper: 0.836}         # Table I, G_VA^Y (eq 14)
  C_VA: {value: 0.1591920629231959, range: [0, 1], paper: 0.161}           # Table I, C_VA (eq 14)
  G_BFP_Y: {value: 0.03418042789186458, range: [0, 1], paper: 0.242}        # Table I, G_BFP^Y (eq 15)
  C_BFP: {value: 0.01872177461803216, range: [0.0, 0.2], paper: 0.199}          # Table I, C_BFP (eq 15)
  G_BFP_FS: {value: 0.28618973903229233, range: [0, 1], paper: 0.379}       # Table I 2nd "G_BFP^F" = swing force gain of eq 15

  # --- Forelimb stance, eqs 16-21 ---
  G_SF_F: {value: 6.384087003635495, range: [3.0, 7.0], paper: 6.952}         # Table I, G_SF^F (eq 16; also eq 18 as printed)
  G_SF_L: {value: 85.94820867151374, range: [50.0, 150.0], paper: 50.2}        # Table I, G_SF^L (eqs 16, 22)
  G_SE_L: {value: 50.2, range: [50.0, 150.0]}                                           # G_SE^L (eqs 17, 23): same row, tied to G_SF_L
  l_off_SF: {value: 0.0001460438921548553, range: [-0.0001, 0.0003], paper: 0.000073}  # Table I, l_off,SF (eqs 16, 17, 22, 23)
  G_SF_FA: {value: 0.0005894387746558753, range: [0, 5], paper: 2.02}          # Table I "G_SE^{F,A}" = G_SF^{F,A} of eq 16
  G_SE_F: {value: 258.0608507294589, range: [100.0, 300.0], paper: 255.199} # Table I, G_SE^F (eq 17)
  G_EE_F: {value: 0.9110785496168811, range: [0.0, 7.0]}                                          # not in Table I: EE force gain of eq 18 with ee_symbols: own (= G_SF_F)
  C_EE: {value: 0.43906968067987007, range: [0.0, 0.8], paper: 0.73}             # Table I, C_EE (eq 18)
  G_WF_F: {value: 0.034280334725134025, range: [0.0, 1.0]}                                            # not in Table I: G_WF^F of eq 20 (WE on F^A); our choice, fixed
  C_WF: {value: 0.3377650977645413, range: [0.2, 0.4], paper: 0.2058}         # Table I, C_WF (eq 21)

  # --- Forelimb swing, eqs 22-27 ---
  G_SF_Y: {value: 0.4396202622855487, range: [0, 1], paper: 0.009}         # Table I "G_SF^Y, G_SE^Y" (eq 22)
  G_SE_Y: {value: 0, range: [0, 1]}                                          # G_SE^Y (eq 23): same row, tied to G_SF_Y
  G_EF_Y: {value: 0.14093394336470977, range: [0, 1], paper: 0.017}         # Table I 1st "G_EF^Y, G_EE^Y" (eq 25)
  G_EE_Y: {value: 0, range: [0, 1]}                                          # G_EE^Y (eq 24): same row, tied to G_EF_Y
  G_EF_L: {value: 240.76279499802513, range: [0, 800], paper: 543.8}     # Table I "G_EF^L, G_EE^L" (eq 25)
  G_EE_L: {value: 0, range: [0, 800]}                                          # G_EE^L (eq 24): same row, tied to G_EF_L
  l_off_EF: {value: 0.0}                                          # not in Table I (eqs 24-25): 0 = stretch counted from l_opt
  G_WF_Y: {value: 0.009400627806711359, range: [0, 1], paper: 0.095}         # Table I 2nd "G_EF^Y, G_EE^Y" read as G_WF^Y (eq 27)
  G_WE_Y: {value: 0, range: [0, 1]}                                          # G_WE^Y (eq 26): same row, tied to G_WF_Y

  # --- Baseline stimulations S_0 (not in Table I): a small tonic tone, 5x the floor of 0.01 ---
  S0_IP: {value: 0.05662027841446298, range: [0.01, 0.5]}    # our baseline; the reflex terms carry the phase-specific activity
  S0_BFA: {value: 0.401548008311104, range: [0.01, 0.5]}   # our baseline
  S0_BFP: {value: 0.11647429354016443, range: [0.01, 0.5]}   # our baseline
  S0_VA: {value: 0.2948715519684202, range: [0.01, 0.5]}    # our baseline
  S0_SF: {value: 0.014201923626924537, range: [0.01, 0.5]}    # our baseline
  S0_SE: {value: 0.16137607863269696, range: [0.01, 0.5]}    # our baseline; also EE's baseline in eqs 18, 24 as printed
  S0_EF: {value: 0.19702802330344835, range: [0.01, 0.5]}    # our baseline
  S0_EE: {value: 0.12040873457252689, range: [0.01, 0.5]}    # our baseline; used only with ee_symbols: own
  S0_WF: {value: 0.021199128554747558, range: [0.01, 0.5]}    # our baseline
  S0_WE: {value: 0.06625095301926395, range: [0.01, 0.5]}    # our baseline

  # --- Support feedback (ours, not in the paper; 0 = the laws as printed; docs/model.md) ---
  G_VA_Fplus: {value: 0.0}      # VA own-force feedback in stance, + G F_VA/F_max (III-B-1 text: "F+")
  G_EE_Fplus: {value: 0.0}      # EE own-force feedback in stance, + G F_EE/F_max
  G_stance_L: {value: 29.170341631554926, range: [20, 100]}      # stance stretch reflex of the knee/elbow/wrist muscles, + G (l_CE/l_opt - 1)
  G_stance_V: {value: 0.591475747930647, range: [0, 2]}      # s; their velocity reflex, + G v_CE/l_opt
  G_stance_Lp: {value: 11.00449210504159, range: [0, 30]}     # the same stretch reflex for the hip and shoulder muscles
  G_stance_Vp: {value: 1.15304366806305, range: [0, 2]}     # s; and their velocity reflex
  G_swing_L: {value: 33.03600858089701, range: [20, 80]}       # swing laws: stretch reflex of every muscle, + G (l_CE/l_opt - 1)
  G_swing_V: {value: 0.5287784360494935, range: [0, 2]}       # s; swing laws: velocity reflex, + G v_CE/l_opt
  G_tilt_roll: {value: 12.92503993550766, range: [0, 30]}     # 1/rad; vestibular reflex: VA/EE + G x roll that lowers the leg's side
  G_tilt_pitch: {value: 3.8539036824162576, range: [0, 30]}    # 1/rad; VA/EE + G x pitch that lowers the leg's girdle
  swing_onset_rg: {value: 0.3}  # RG output that starts a swing with options.swing_onset: cpg

  # --- Sensing (not in the paper) ---
  stance_F_on: {value: 0.05}    # stance when the foot force exceeds 5 % of body weight
  stance_F_off: {value: 0.02}   # swing when it drops below 2 % of body weight (hysteresis)
  force_delay: {value: 0.0}     # s; no neural delay (the paper names none; Geyer uses 5-20 ms)
  length_delay: {value: 0.0}    # s; no neural delay
  lambda_IP: {value: -0.11549010220381195, range: [-0.3, -0.05]}
  lambda_BFA: {value: 0.20169979385917972, range: [0.05, 0.3]}
  lambda_VA: {value: 0.1661532007212612, range: [0.05, 0.3]}
  lambda_BFP: {value: -0.09845383420729693, range: [-0.3, 0]}
  lambda_SF: {value: -0.05054300867522993, range: [-0.3, -0.05]}
  lambda_SE: {value: 0.15012863321846315, range: [0.05, 0.3]}
  lambda_EF: {value: -0.2516316015690621, range: [-0.3, -0.05]}
  lambda_EE: {value: 0.23017318013755897, range: [0.05, 0.3]}
  lambda_WF: {value: -0.22889419222476626, range: [-0.3, 0.3]}
  lambda_WE: {value: 0.12449579106142855, range: [-0.3, 0.3]}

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
  swing_posture: shifted
  swing_end: burst
