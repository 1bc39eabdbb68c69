# walk.yaml with the values found by felis optimize configs/optimize/walk_stage62.yaml
# (its free keys set, its controller parameters = the run's best.yaml)
name: walk
model: ../../../../configs/models/cat_walking_ef2.yaml
duration: 5.0
timestep: 0.001
record_every: 5
measure_from: 2.0
terrain:
  friction: 0.9
start:
  drop_height: 0.005
controller:
  type: reflex
  params: ../best.yaml
  cpg:
    gait: walk
    period: 0.7904420438616406
    drive: 0.7641269980631056
    coupling_gain: 0.2
    feedback_gain: 0.0
    stance_fraction: 0.5764672530786152
output:
  timeseries: true
  summary: true
  plots: true
  snapshots: true
  video: true
physics:
  solver_iterations: 20
