# Muscle test bench: the MTU shortened at constant speed under full stimulation.
kind: muscle
name: isokinetic
duration: 0.5
timestep: 0.0005
muscle: {f_max: 100, l_opt: 0.1, l_slack: 0.2, v_max: 12}
protocol: {type: isokinetic, l_mtu_start: 0.33, velocity: -0.1, stimulation: 1.0}
