command: felis optimize configs/optimize/walk_stage8.yaml --set generations=28
algorithm: cmaes
generations_done: 28
evaluations_this_process: 0
wall_seconds_this_process: 0.005553521999900113
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
