command: felis optimize configs/optimize/walk_stage52.yaml
algorithm: cmaes
generations_done: 20
evaluations_this_process: 336
wall_seconds_this_process: 1182.086184109001
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
