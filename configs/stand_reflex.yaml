# The cat standing on the paper's reflex laws (eqs 8-21) plus the support feedback
# (params/stand_support.yaml, docs/model.md "Support feedback"). The CPG runs (walk pattern) but
# the swing onset is the printed one (a leg swings only when its foot unloads), so no leg steps.
# With params/paper.yaml instead (the laws as printed) the same scenario falls at 0.83 s.
name: stand_reflex
model: models/cat.yaml
duration: 5.0        # s
timestep: 0.001      # s, physics step
record_every: 5      # physics steps per recorded sample (5 ms)
terrain:
  friction: 0.9
start:
  drop_height: 0.005 # m above the standing height
controller:
  type: reflex
  params: params/stand_support.yaml
  cpg:
    gait: walk
    period: 0.9
    drive: 1.0
    coupling_gain: 0.2
    feedback_gain: 0.0
output:
  timeseries: true
  summary: true
