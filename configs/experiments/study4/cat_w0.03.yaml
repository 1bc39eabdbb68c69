# Walking study, part 4 (docs/history/walking-study.md): study3/cat_splay.yaml (the walking cat)
# with feet 0.03 m wide across (foot_width, docs/model.md, Body).
base: ../study3/cat_splay.yaml

legs:
  forelimb:
    foot_width: 0.03
  hindlimb:
    foot_width: 0.03
