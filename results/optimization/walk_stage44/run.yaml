command: felis optimize configs/optimize/walk_stage44.yaml
algorithm: cmaes
generations_done: 40
evaluations_this_process: 656
wall_seconds_this_process: 2074.343871606001
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
