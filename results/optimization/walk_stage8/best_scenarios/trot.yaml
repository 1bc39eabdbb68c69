# trot.yaml with the values found by felis optimize configs/optimize/walk_stage8.yaml --set generations=28
# (its free keys set, its controller parameters = the run's best.yaml)
name: trot
model: ../../../../configs/models/cat_walking.yaml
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
    gait: trot
    period: 0.5748655152592044
    drive: 1.0064136027778903
    coupling_gain: 0.2
    feedback_gain: 0.0
    stance_fraction: 0.5383597897661818
output:
  timeseries: true
  summary: true
  plots: true
  snapshots: true
  video: true
