# Walking study, part 2: cat_strong.yaml with the legs attached 9 cm either side of the midline
# (the cat's are at 4.0 / 4.5 cm). NOT a cat: a check of how much lateral support the sagittal-hinge
# legs lack (docs/history/walking-study.md, part 2).
base: cat_strong.yaml

legs:
  forelimb:
    attachment: [0.125, 0.090, -0.036]
  hindlimb:
    attachment: [-0.125, 0.090, -0.020]  # hip joint, left side
