# The paper's lateral-sequence walk: the muscle-reflex controller with the CPG input of this pattern.
# walk.yaml, slow.yaml and trot.yaml name the same model and parameter file and differ only in
# controller.cpg (the "stimulation signal to the CPG": coupling pattern, period, drive, stance fraction). The model
# and parameters are issue 17's stage 49 (docs/results.md); the CPG inputs are that search's:
#   felis optimize configs/optimize/walk_stage49.yaml
name: walk
model: models/cat_walking_ef2.yaml
duration: 5.0        # s
timestep: 0.001      # s, physics step
record_every: 5      # physics steps per recorded sample (5 ms, the paper's control cycle)
measure_from: 2.0    # s; speeds, strides and phases from here on (after the start-up)
physics:
  solver_iterations: 20 # Bullet's contact solver; 10 are not converged (docs/performance.md)
terrain:
  friction: 0.9
start:
  drop_height: 0.005 # m above the standing height
controller:
  type: reflex
  params: params/optimized.yaml
  cpg:
    gait: walk        # inter-leg coupling pattern
    period: 0.7401306274237603 # s, RG cycle period (walk_stage49's, docs/results.md)
    drive: 0.8409044006356045 # tonic drive c of the RG neurons (walk_stage49's)
    coupling_gain: 0.2
    feedback_gain: 0.0 # foot-contact entrainment of the RG (0 = off)
    stance_fraction: 0.567297584144699 # RG extensor-phase fraction (walk_stage49's)
output:
  timeseries: true
  summary: true
  plots: true        # torso.png, torque.png, pf.png, gait.png
  snapshots: true    # snapshots.png
  video: true        # video.mp4 (30 fps, real-time length)
