# The paper's slower lateral-sequence walk: the muscle-reflex controller with the CPG input of this pattern.
# walk.yaml, slow.yaml and trot.yaml name the same model and parameter file and differ only in
# controller.cpg (the "stimulation signal to the CPG": coupling pattern, period, drive).
name: slow
model: ../../../models/cat_walking.yaml
duration: 5.0        # s
timestep: 0.001      # s, physics step
record_every: 5      # physics steps per recorded sample (5 ms, the paper's control cycle)
min_swing: 0.04
terrain:
  friction: 0.9
start:
  drop_height: 0.005 # m above the standing height
controller:
  type: reflex
  params: ../params_g3a.yaml
  cpg:
    gait: walk        # inter-leg coupling pattern
    period: 1.090020714671743     # s, RG cycle period
    drive: 1.0         # tonic drive c of the RG neurons
    coupling_gain: 0.2
    feedback_gain: 0.0 # foot-contact entrainment of the RG (0 = off)
output:
  timeseries: false
  summary: true
  plots: false        # torso.png, torque.png, pf.png, gait.png
  snapshots: false    # snapshots.png
  video: false        # video.mp4 (30 fps, real-time length)
fitness:
  fall_gain: 5000          # 1/s: a fall costs more than any walking cat's f_stim
  desired_distance: 0.8     # m in 5 s: the stride frequency of this pattern x about 0.2 m
  scale_desired_distance: true  # d_l = desired_distance x duration / 5 s (the same speed)
  distance_threshold: 0.1  # m: penalise any distance more than 10 cm from it
  phase_gain: 20000        # per cycle of footfall phase error against the CPG pattern
