# Walking study, part 3 (docs/history/walking-study.md): study2/cat_strong.yaml (the six
# anti-gravity muscles at twice their F_max) with every leg splayed 12 degrees outward
# (splay_deg): the feet stand about 4.4 cm further out than the hips and shoulders, the lateral
# support the sagittal-hinge legs lack. The study adopted it as models/cat_walking.yaml; this file
# is that model under the name the study's runs used.
base: ../../models/cat_walking.yaml
name: cat
