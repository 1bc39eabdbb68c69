command: felis optimize configs/optimize/walk_stage40.yaml --set generations=15
algorithm: cmaes
generations_done: 15
evaluations_this_process: 0
wall_seconds_this_process: 0.0017158050000034564
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
