command: felis optimize configs/optimize/gait_port.yaml
algorithm: cmaes
generations_done: 24
evaluations_this_process: 400
wall_seconds_this_process: 377.3632824000015
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
