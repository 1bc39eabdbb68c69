# Muscle test bench: a Geyer-Herr MTU held at a fixed length under full stimulation.
# At l_mtu = l_slack (1 + eps_ref) + l_opt = 0.2 * 1.04 + 0.1 = 0.308 m the fibre sits at l_opt and
# the tendon at its reference strain, so the force settles at F_max (100 N).
kind: muscle
name: iso
duration: 1.5
timestep: 0.0005
muscle: {f_max: 100, l_opt: 0.1, l_slack: 0.2, v_max: 12}
protocol: {type: isometric, l_mtu: 0.308, stimulation: 1.0}
