command: felis optimize configs/optimize/walk_stage22.yaml
algorithm: cmaes
generations_done: 10
evaluations_this_process: 264
wall_seconds_this_process: 1515.249507408007
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
