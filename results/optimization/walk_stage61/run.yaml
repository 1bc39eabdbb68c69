command: felis optimize configs/optimize/walk_stage61.yaml
algorithm: cmaes
generations_done: 30
evaluations_this_process: 496
wall_seconds_this_process: 1017.2037453550001
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
