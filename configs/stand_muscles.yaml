# The cat standing for 5 s on its muscles alone (muscle_stand: a reflex harness, not the paper's controller).
name: stand_muscles
model: models/cat.yaml
duration: 5.0        # s
timestep: 0.001      # s, physics step
record_every: 5      # physics steps per recorded sample (5 ms)
terrain:
  friction: 0.9
start:
  drop_height: 0.02  # m above the standing height
controller:
  type: muscle_stand
output:
  timeseries: true
  summary: true
