# felis cat model: a domestic cat of about 4 kg (keys and units: docs/configuration.md).
#
# Frames: x forward, y left, z up. Every joint is a sagittal hinge; a positive joint angle swings the
# distal end of the child segment backward; all angles are 0 when every segment hangs straight
# down. Angles are in degrees here, radians inside the engine.
#
# Masses: no verbatim cat segment masses were at hand (Hoy & Zernicke 1985 is the usual source), so
# each leg segment's mass is its capsule volume (solid cylinder pi r^2 L) at tissue density
# 1060 kg/m^3 (mammalian muscle, Mendez & Keys 1960); the torso takes the rest of 4.0 kg.
# Left and right legs are mirror images (the y of `attachment` changes sign).
name: cat

torso:
  # Trunk with head, neck and tail lumped: 0.34 m long (shoulder-hip 0.25 m plus 4.5 cm each end),
  # 0.11 m wide, 0.09 m deep.
  size: [0.34, 0.11, 0.09]
  mass: 3.30  # kg = 4.0 kg - 2 x 0.1444 (forelimbs) - 2 x 0.2045 (hindlimbs), rounded

legs:
  forelimb:
    # Shoulder joint (humeral head; the scapula is not modelled) in the torso frame, left side.
    # z is lower than the hip's so that both girdles stand level without a scapula.
    attachment: [0.125, 0.040, -0.036]
    foot_radius: 0.008  # m, paw pad sphere
    segments:
      upper_arm: {length: 0.0957, radius: 0.017, mass: 0.092}  # humerus 9.57 cm; pi 0.017^2 L rho
      forearm: {length: 0.0848, radius: 0.012, mass: 0.043}    # radius bone 8.48 cm
      paw: {length: 0.035, radius: 0.009, mass: 0.0094}        # metacarpus ~3.5 cm (estimate)
    joints:
      # reference_deg: the standing posture; range_deg: soft limits (a spring acts beyond them).
      shoulder: {reference_deg: 35, range_deg: [-40, 80]}
      elbow: {reference_deg: -40, range_deg: [-110, 0]}
      wrist: {reference_deg: -15, range_deg: [-60, 40]}
  hindlimb:
    attachment: [-0.125, 0.045, -0.020]  # hip joint, left side
    foot_radius: 0.008
    segments:
      thigh: {length: 0.1042, radius: 0.019, mass: 0.125}  # femur 10.42 cm
      shank: {length: 0.111, radius: 0.013, mass: 0.062}   # tibia = 1.066 x femur (crural index)
      foot: {length: 0.065, radius: 0.009, mass: 0.0175}   # metatarsus ~6.5 cm (estimate)
    joints:
      hip: {reference_deg: -40, range_deg: [-100, 40]}
      knee: {reference_deg: 90, range_deg: [20, 150]}
      ankle: {reference_deg: -70, range_deg: [-140, -10]}

# Passive knee-ankle compliance (paper III-A): a torsional spring on knee + ankle keeps the foot's
# orientation relative to the thigh (pantograph-like); q_ref defaults to the reference posture's
# knee + ankle (20 deg).
knee_ankle:
  enabled: true
  stiffness: 10.0  # N m/rad
  damping: 0.01   # N m s/rad

# Muscles (engine/muscle). Derivations and the standing strength check: docs/model.md, "Muscles".
#
# Keys (every number SI unless the key says otherwise):
#   muscles.hindlimb.<IP|BFA|BFP|VA>, muscles.forelimb.<SF|SE|EF|EE|WF|WE>: one muscle, applied to
#     both the left and the right leg (LH/RH, LF/RF).
#   f_max    N        maximal isometric force F_max (= PCSA x 25 N/cm^2)
#   l_opt    m        optimal fibre (CE) length
#   l_slack  m        tendon slack length; l_MTU at the reference posture = l_slack + l_opt
#   v_max    l_opt/s  maximal shortening velocity, a positive number
#   rho      -        arm factor (pennation / path); effective arm = rho * r for BOTH the length
#                     change and the torque (virtual work holds). Default 1.
#   crossings: list of the joints the muscle crosses (1 or 2), each:
#     joint        hip | knee | ankle (hindlimb), shoulder | elbow | wrist (forelimb)
#     r            m    moment arm (the peak arm for a cosine arm)
#     arm          constant | cosine     r(phi) = r or r cos(phi - phi_max)
#     phi_ref_deg  deg  joint angle where the crossing adds no length (the reference posture)
#     phi_max_deg  deg  angle of the largest arm (cosine only; ignored for constant)
#     sign         +1 | -1  sign of the torque on the joint angle (+ increases the angle)
# Optional per muscle (documented defaults): tau_act 0.01 s, tau_deact 0.01 s, l_ref (m, l_MTU at
# the reference posture, default l_slack + l_opt), and per crossing rho (default: the muscle's).
#
# Joint angles: positive moves the distal end of the segment backward; zero = hanging straight
# down. Reference posture (deg): hip -40, knee 90, ankle -70; shoulder 35, elbow -40, wrist -15.
#
# How the numbers were chosen (no cat data set with all of these exists in the references):
#   - moment arms: cat-sized estimates, about 1/10 of the segment length for the proximal joints
#     (hip/shoulder 12-15 mm), ~10 mm knee (patella) and elbow, 8 mm olecranon, 6 mm wrist.
#   - l_opt: long enough that a +-0.5 rad joint excursion stays within +-0.21 l_opt (f_l >= 0.85
#     at the ends; WF +-0.30 l_opt for +-1 rad); cat soleus fibres are 41.7 mm (Sacks & Roy 1982) for
#     scale; fibres of the lumped groups are taken at 20-50 mm.
#   - l_slack: estimated MTU length along the segment minus l_opt.
#   - f_max: sized so that standing needs A ~ 0.3 in the stance muscles (SF, EE, WF, VA), i.e.
#     ~3x margin for walking peaks; the implied muscle mass (f_max / 25 N/cm^2 * l_opt * 1.06
#     g/cm^3) is given beside each one as a plausibility check (cat soleus: 42 N, Herzog & Leonard
#     2002).
#   - v_max: 10 l_opt/s for all (mixed fibre types; cat soleus, a slow muscle, is 4.5 l_opt/s,
#     Scott, Brown & Loeb 1996; Geyer's human fast muscles 12).
muscles:
  hindlimb:
    IP:    # iliopsoas, hip flexor (swing). implied mass 8.9 g
      f_max: 60.0       # N; 2.4 cm^2 x 25 N/cm^2; swing hip flexion needs ~0.35 N m (0.3 kg leg)
      l_opt: 0.035      # m; +-0.5 rad x 12 mm = +-6 mm = +-0.17 l_opt
      l_slack: 0.045    # m; MTU ~80 mm (lumbar spine to lesser trochanter) - l_opt
      v_max: 10.0       # l_opt/s
      rho: 1.0
      crossings:
        - {joint: hip, r: 0.012, arm: constant, phi_ref_deg: -40.0, phi_max_deg: -40.0, sign: -1}
    BFA:   # biceps femoris anterior, hip extensor (stance propulsion). implied mass 19.1 g
      f_max: 100.0      # N; 4.0 cm^2 x 25 N/cm^2
      l_opt: 0.045      # m; +-0.5 rad x 15 mm = +-0.17 l_opt
      l_slack: 0.045    # m; MTU ~90 mm (ischium to distal femur) - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: hip, r: 0.015, arm: constant, phi_ref_deg: -40.0, phi_max_deg: -40.0, sign: +1}
    BFP:   # biceps femoris posterior (+ semitendinosus), hip extensor and knee flexor. 12.7 g
      f_max: 60.0       # N; 2.4 cm^2 x 25 N/cm^2
      l_opt: 0.050      # m; combined hip + knee excursion +-(7.5 + 5) mm = +-0.25 l_opt
      l_slack: 0.060    # m; MTU ~110 mm (ischium to proximal tibia) - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: hip, r: 0.015, arm: constant, phi_ref_deg: -40.0, phi_max_deg: -40.0, sign: +1}
        - {joint: knee, r: 0.010, arm: constant, phi_ref_deg: 90.0, phi_max_deg: 90.0, sign: +1}
    VA:    # vastii, knee extensor (stance support). implied mass 23.3 g
      f_max: 220.0      # N; 8.8 cm^2 x 25 N/cm^2; holds the knee (0.77 N m) at A = 0.35
      l_opt: 0.025      # m; +-0.5 rad x 10 mm = +-0.20 l_opt
      l_slack: 0.060    # m; MTU ~85 mm (femur via patella to tibial tuberosity) - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: knee, r: 0.010, arm: constant, phi_ref_deg: 90.0, phi_max_deg: 90.0, sign: -1}
  forelimb:
    SF:    # shoulder flexors/protractors (stance support). implied mass 11.9 g
      f_max: 80.0       # N; 3.2 cm^2 x 25 N/cm^2; holds the shoulder (0.40 N m) at A = 0.33
      l_opt: 0.035      # m; +-0.5 rad x 15 mm = +-0.21 l_opt
      l_slack: 0.035    # m; MTU ~70 mm - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: shoulder, r: 0.015, arm: constant, phi_ref_deg: 35.0, phi_max_deg: 35.0, sign: -1}
    SE:    # shoulder extensors/retractors (latissimus, teres, posterior deltoid). 11.9 g
      f_max: 80.0       # N; 3.2 cm^2 x 25 N/cm^2
      l_opt: 0.035      # m; +-0.21 l_opt for +-0.5 rad
      l_slack: 0.055    # m; MTU ~90 mm - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: shoulder, r: 0.015, arm: constant, phi_ref_deg: 35.0, phi_max_deg: 35.0, sign: +1}
    EF:    # brachialis, elbow flexor (swing). implied mass 4.2 g
      f_max: 40.0       # N; 1.6 cm^2 x 25 N/cm^2
      l_opt: 0.025      # m; +-0.5 rad x 10 mm = +-0.20 l_opt
      l_slack: 0.035    # m; MTU ~60 mm - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: elbow, r: 0.010, arm: constant, phi_ref_deg: -40.0, phi_max_deg: -40.0, sign: -1}
    EE:    # triceps brachii, elbow extensor (stance support). implied mass 9.5 g
      f_max: 90.0       # N; 3.6 cm^2 x 25 N/cm^2; holds the elbow (0.21 N m) at A = 0.29
      l_opt: 0.025      # m; +-0.5 rad x 8 mm = +-0.16 l_opt
      l_slack: 0.050    # m; MTU ~75 mm (scapula/humerus to olecranon) - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: elbow, r: 0.008, arm: constant, phi_ref_deg: -40.0, phi_max_deg: -40.0, sign: +1}
    WF:    # wrist (palmar) flexors: flexor carpi ulnaris, palmaris longus. implied mass 5.9 g
      f_max: 70.0       # N; 2.8 cm^2 x 25 N/cm^2; holds the wrist (0.13 N m) at A = 0.32
      l_opt: 0.020      # m; +-1 rad x 6 mm = +-0.30 l_opt (large swing palmar flexion)
      l_slack: 0.060    # m; MTU ~80 mm (medial epicondyle to carpus) - l_opt
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: wrist, r: 0.006, arm: constant, phi_ref_deg: -15.0, phi_max_deg: -15.0, sign: +1}
    WE:    # wrist extensors: extensor carpi ulnaris, extensor digitorum. implied mass 3.4 g
      f_max: 40.0       # N; 1.6 cm^2 x 25 N/cm^2
      l_opt: 0.020      # m
      l_slack: 0.060    # m
      v_max: 10.0
      rho: 1.0
      crossings:
        - {joint: wrist, r: 0.006, arm: constant, phi_ref_deg: -15.0, phi_max_deg: -15.0, sign: -1}
