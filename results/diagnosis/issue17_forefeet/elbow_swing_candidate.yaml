# Issue 17 diagnosis (helper h-diag, 2026-12-15): walk_stage2's best.yaml with the elbow swing set
# recommended as a search start: G_EF_Y 0.8 (was 0.270), lambda_EF -0.27 (was -0.142, range
# widened to [-0.4, 0]), lambda_EE 0.27 (was 0.127, range widened to [0, 0.4]),
# options.ef_swing_drive: excitatory. Not an optimiser output; measures in README.md.
parameters:
  phi_1_H: {value: 22.24042508174965, range: [-20, 30], paper: 0.034}
  phi_2_H: {value: 2.0927618936355254, range: [-20, 30], paper: 0.23}
  phi_1_F: {value: -14.217061508247244, range: [-20, 30], paper: 3.934}
  phi_2_F: {value: 10.68795232869774, range: [-20, 30], paper: 0.0143}
  psi_1_H: {value: 16.333917486000313, range: [1, 60], paper: 13.234}
  psi_2_H: {value: 24.802002847468266, range: [1, 60], paper: 29.756}
  psi_1_F: {value: 3.2368322085340084, range: [0.5, 60], paper: 1.32}
  psi_2_F: {value: 40.865984764383015, range: [1, 60], paper: 32.12}
  G_BFA_F: {value: 0.13318667732977363, range: [0, 4], paper: 3.455}
  G_IP_F: {value: 1.5434139979902006, range: [0, 4]}
  G_BFA_L: {value: 788.3854002096606, range: [0, 1100], paper: 1080}
  G_IP_L: {value: 986.6275970590482, range: [0, 1100]}
  l_off_BFA: {value: 0.00030754407007687766, range: [2e-04, 6e-04], paper: 0.000247}
  l_off_IP: {value: 0.000247}
  G_BFP_F: {value: 0.7592485749554508, range: [0, 8.5], paper: 3.51}
  G_VA_F: {value: 0.5978203828644839, range: [0, 3]}
  C_BFP_s: {value: 0.6277672351032314, range: [0, 1.35], paper: 0.9846}
  G_BFA_Y: {value: 0.4550119713826343, range: [0, 1]}
  G_IP_Y: {value: 0.06673589150231941, range: [0, 1]}
  G_BFA_LS: {value: 173.9097378604473, range: [0, 400], paper: 238.2}
  G_IP_LS: {value: 81.66217163136272, range: [0, 400]}
  G_VA_Y: {value: 0.46895925623906626, range: [0, 1], paper: 0.836}
  C_VA: {value: 0, paper: 0.161}
  G_BFP_Y: {value: 0.9133934483147994, range: [0, 1], paper: 0.242}
  C_BFP: {value: 0.0422170621971009, range: [0, 0.2], paper: 0.199}
  G_BFP_FS: {value: 0.035578579486340786, range: [0, 1], paper: 0.379}
  G_SF_F: {value: 5.233338765776691, range: [3, 7], paper: 6.952}
  G_SF_L: {value: 112.44314526062347, range: [50, 150], paper: 50.2}
  G_SE_L: {value: 50.2}
  l_off_SF: {value: 0.0002732453911716514, range: [-1e-04, 3e-04], paper: 7.3e-05}
  G_SF_FA: {value: 2.9581571828463757, range: [0, 5], paper: 2.02}
  G_SE_F: {value: 119.07555253406368, range: [100, 300], paper: 255.199}
  G_EE_F: {value: 1.7661439773138758, range: [0, 7]}
  C_EE: {value: 0.8, range: [0, 0.8], paper: 0.73}
  G_WF_F: {value: 0.7231366830792817, range: [0, 1]}
  C_WF: {value: 0.3580877508242603, range: [0.2, 0.4], paper: 0.2058}
  G_SF_Y: {value: 0.12384628153509519, range: [0, 1], paper: 0.009}
  G_SE_Y: {value: 0.24718621594415138, range: [0, 1]}
  G_EF_Y: {value: 0.8, range: [0, 1], paper: 0.017}
  G_EE_Y: {value: 0.12799488896799643, range: [0, 1]}
  G_EF_L: {value: 2.2369323247428454, range: [0, 800], paper: 543.8}
  G_EE_L: {value: 209.90739051342882, range: [0, 800]}
  l_off_EF: {value: 0}
  G_WF_Y: {value: 0.42879526730671524, range: [0, 1], paper: 0.095}
  G_WE_Y: {value: 0.19266733149464585, range: [0, 1]}
  S0_IP: {value: 0.009551510537231085, range: [0, 0.7]}
  S0_BFA: {value: 0.31444037791816287, range: [0, 0.7]}
  S0_BFP: {value: 0.24203636232243164, range: [0, 0.7]}
  S0_VA: {value: 0.40087337001984574, range: [0, 0.7]}
  S0_SF: {value: 0.06610862074948154, range: [0, 0.7]}
  S0_SE: {value: 0.09852354824950807, range: [0, 0.7]}
  S0_EF: {value: 0.25891622887795285, range: [0, 0.7]}
  S0_EE: {value: 0.4119666510133884, range: [0, 0.7]}
  S0_WF: {value: 0.11791043884909377, range: [0, 0.7]}
  S0_WE: {value: 0.16360353574561037, range: [0, 0.7]}
  G_VA_Fplus: {value: 0}
  G_EE_Fplus: {value: 0}
  G_stance_L: {value: 30.1587168473615, range: [5, 100]}
  G_stance_V: {value: 0.9045875768847245, range: [0, 2]}
  G_stance_Lp: {value: 23.12477770913276, range: [0, 60]}
  G_stance_Vp: {value: 0.8703001811260092, range: [0, 2]}
  G_swing_L: {value: 12.878251438234857, range: [5, 80]}
  G_swing_V: {value: 0.8941745457225159, range: [0, 2]}
  G_tilt_roll: {value: 24.077572921228377, range: [0, 30]}
  G_tilt_pitch: {value: 0.9776361320006435, range: [0, 30]}
  swing_onset_rg: {value: 0.3}
  swing_onset_unload: {value: 0.15316468138401146, range: [0.03, 0.3]}
  stance_F_on: {value: 0.05}
  stance_F_off: {value: 0.02}
  force_delay: {value: 0}
  length_delay: {value: 0}
  lambda_IP: {value: -0.06615011945725759, range: [-0.2, 0]}
  lambda_BFA: {value: 0.06475729360406056, range: [0, 0.2]}
  lambda_VA: {value: 0.12359813188190956, range: [0, 0.2]}
  lambda_BFP: {value: -0.014730088362939063, range: [-0.2, 0.05]}
  lambda_SF: {value: -0.06387082668368271, range: [-0.2, 0.02]}
  lambda_SE: {value: 0.06053960004195853, range: [-0.05, 0.2]}
  lambda_EF: {value: -0.27, range: [-0.4, 0]}
  lambda_EE: {value: 0.27, range: [0, 0.4]}
  lambda_WF: {value: 0.07720556336986113, range: [-0.12, 0.12]}
  lambda_WE: {value: -0.11975279278802106, range: [-0.12, 0.12]}
  lambda_stance_IP: {value: -0.022839842984176087, range: [-0.15, 0.15]}
  lambda_stance_BFA: {value: -0.04048752696438194, range: [-0.2, 0.1]}
  lambda_stance_BFP: {value: 0.10690499040442465, range: [-0.15, 0.15]}
  lambda_stance_VA: {value: -0.008881200259938066, range: [-0.15, 0]}
  lambda_stance_SF: {value: 0.05374474130463485, range: [-0.15, 0.15]}
  lambda_stance_SE: {value: 0.06541316679182645, range: [-0.15, 0.15]}
  lambda_stance_EF: {value: -0.02664797856076309, range: [-0.15, 0.15]}
  lambda_stance_EE: {value: -0.011690585169540378, range: [-0.15, 0]}
  lambda_stance_WF: {value: -0.06640898923242747, range: [-0.15, 0.15]}
  lambda_stance_WE: {value: -0.04752797770825018, range: [-0.15, 0.15]}
  G_tilt_roll_rate: {value: 1.6091260276563177, range: [0, 2]}
  G_tilt_pitch_rate: {value: 0.14216451948739744, range: [0, 2]}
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
