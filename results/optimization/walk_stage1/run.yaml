command: felis optimize configs/optimize/walk_stage1.yaml --set generations=52
algorithm: cmaes
generations_done: 52
evaluations_this_process: 0
wall_seconds_this_process: 0.02151917900027911
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
