scenario: walk
duration: 60
mass: 3.9978
distance: 0.18958851325642603
mean_speed: 0.07143500876278785
steady_speed: 0.21317354357281437
fell: true
t_stop: 2.6539999999998187
fall_reason: body contact
f_stim: 3434.5386444933547
f_fall: 1146.9200000000037
f_dis: 2.810411486743574
f_osc: 390.8435116361576
f_phase: 1.5
F1: 36789.68837936484
F2: 418.1318229675291
torso_ax_rms: 1.2754801827941904
torso_ax_range: [-0.8048339583997532, 3.9788649295283474]
torso_height_mean: 0.22554228275982577
reference_height: 0.2366130763713918
duty_factor:
  LF: 1
  RF: 0.6384615384615384
  LH: 0.16153846153846155
  RH: 0.9153846153846154
grf_mean:
  LF: 16.9822295398517
  RF: 5.0676397259581485
  LH: 0.8670353724277433
  RH: 11.566494830738744
stride_frequency: 0
strides: 0
phase_offset:
  LF: 0
  RF: 0
  RH: 0
steps: 60000
survived_fraction: 0.044233333333330314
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
  RF: 1
  LH: 0
  RH: 0
phase_error_max: 0.5
cost_of_transport: 0.5957647049018499
speed_fluctuation: 0.15760399440743253
forward_window_fraction: 1
