# Stage 18's search space (configs/optimize/walk_stage18.yaml): stage 17's space with VA's
# own-foot-load feedback free (G_VA_Fleg in [0, 2]; docs/model.md, "Support feedback") and VA's
# swing set point widened to [0, 0.25] (was [0, 0.2]). In stage 15's trot the supporting hind
# leg loses its knee drive whenever the other hind leg swings: eq 11's F^A F^B is then zero
# (those two feet are the swinging diagonal), the knee yields, the hindquarters sink 15-18 mm and
# the swinging foot lands 69 ms into its 248 ms swing law and is dragged (hind clearance 3-5 mm).
# A higher lambda_VA silences VA's stretch reflex in swing so the knee can flex (0.18: 20-60 mm
# of clearance), but the cat then falls unless the supporting leg holds (trace study of
# 2026-12-20, results/optimization/walk_stage18/README.md).
base: ../stage17/walking_space.yaml
parameters:
  G_VA_Fleg: {value: 0.0, range: [0, 2]}
  lambda_VA: {value: 0.1311639745985127, range: [0, 0.25]}
