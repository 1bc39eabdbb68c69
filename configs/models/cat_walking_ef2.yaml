# The walking cat (cat_walking.yaml) with the elbow flexor EF at twice its F_max, as the six
# anti-gravity muscles there. Why (a trace study of the walk at a 0.85 s CPG period, 2026-12-20):
# EF was the one forelimb muscle left at standing strength, and in the swing it sat at full
# stimulation for 97 % of the airborne time yet made only 29 N of its 40 N (short and shortening),
# about 0.29 N m against the 0.25 N m of EE's tone. The forepaw then lifted in only 58 % of the
# swing laws and flew 0.12 s. With 80 N, on configs/params/optimized.yaml at 0.85 s, the walk fell
# in 0 of 14 start conditions (cat_walking.yaml: 4 of 14) at 0.29 m/s, and the forepaw flew 0.16 s
# with 14 mm clearance (9 mm).
base: cat_walking.yaml
name: cat_walking_ef2

muscles:
  forelimb:
    EF: {f_max: 80.0}  # N; 2 x 40 N (cat.yaml: 1.6 cm^2)
