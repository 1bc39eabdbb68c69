# felis cat model: a domestic cat of about 4 kg (keys and units: docs/configuration.md).
#
# Frames: x forward, y left, z up. Every joint is a sagittal hinge; a positive joint angle swings the
# distal end of the child segment backward; all angles are 0 when every segment hangs straight
# down. Angles are in degrees here, radians inside the engine.
#
# Masses: no verbatim cat segment masses were at hand (Hoy & Zernicke 1985 is the usual source), so
# each leg segment's mass is its capsule volume (solid cylinder pi r^2 L) at tissue density
# 1060 kg/m^3 (shared/reference/neuromechanics.md section 2); the torso takes the rest of 4.0 kg.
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
  stiffness: 1.0  # N m/rad
  damping: 0.01   # N m s/rad
