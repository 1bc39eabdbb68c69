# The walking cat with its legs splayed 20 degrees instead of 12 (issue 17, stage 19): the feet
# stand about 7 cm further out than the hips and shoulders instead of 4.4 cm. The splay is the
# stand-in for the hip and shoulder ab/adduction that the sagittal-hinge legs lack
# (cat_walking.yaml). On stage 15's set with a weaker stance hip brake (lambda_stance_IP 0.03,
# stance_sweep_H 0.08), the walk makes 0.298 m/s with 0.33 m strides but rolls over at 4.5 s at 12
# degrees; at 20 degrees it keeps 0.270 m/s with 0.305 m strides for 20 s (the trot: 0.276 m/s,
# no fall).
base: cat_walking.yaml
name: cat_walking_wide

legs:
  forelimb:
    splay_deg: 20
  hindlimb:
    splay_deg: 20
