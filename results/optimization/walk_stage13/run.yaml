command: felis optimize configs/optimize/walk_stage13.yaml --set generations=9
algorithm: cmaes
generations_done: 9
evaluations_this_process: 160
wall_seconds_this_process: 299.41924551599914
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
