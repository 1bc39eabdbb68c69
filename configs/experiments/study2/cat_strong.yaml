# Walking study, part 2 (docs/history/walking-study.md): configs/models/cat.yaml with the six
# anti-gravity muscles (BFA, VA, SF, SE, EE, WF) at twice their F_max: at standing strength the
# trotting cat's knee collapsed (1.85 -> 2.5 rad at 16-33 N on one hind leg). That is the walking
# cat (models/cat_walking.yaml, which holds the doubled F_max) before part 3 splayed its legs.
base: ../../models/cat_walking.yaml
name: cat

legs:
  forelimb:
    splay_deg: 0
  hindlimb:
    splay_deg: 0
