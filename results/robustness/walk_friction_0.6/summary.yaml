scenario: walk
duration: 60
mass: 3.9978
distance: 0.11285364809338358
mean_speed: 0.10914279312706375
steady_speed: 0
fell: true
t_stop: 1.033999999999997
fall_reason: body contact
f_stim: 1138.2516321645467
f_fall: 1179.32
f_dis: 2.8871463519066163
f_osc: 257.05728622113287
f_phase: 1.5
F1: 36060.498670296874
F2: 271.4872401203437
torso_ax_rms: 0
torso_ax_range: [0, 0]
torso_height_mean: 0
reference_height: 0.2366130763713918
duty_factor:
  LF: 0
  RF: 0
  LH: 0
  RH: 0
grf_mean:
  LF: 0
  RF: 0
  LH: 0
  RH: 0
stride_frequency: 0
strides: 0
phase_offset:
  LF: 0
  RF: 0
  RH: 0
steps: 60000
survived_fraction: 0.01723333333333328
cycle: 0
stride_length: 0
swing_duration:
  LF: 0
  RF: 0
  LH: 0
  RH: 0
foot_clearance:
  LF: 0
  RF: 0
  LH: 0
  RH: 0
short_liftoffs:
  LF: 0
  RF: 0
  LH: 0
  RH: 0
phase_error_max: 0.5
cost_of_transport: 0
speed_fluctuation: 0
forward_window_fraction: 0
