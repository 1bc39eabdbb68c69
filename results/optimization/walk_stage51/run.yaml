command: felis optimize configs/optimize/walk_stage51.yaml
algorithm: cmaes
generations_done: 24
evaluations_this_process: 400
wall_seconds_this_process: 1922.9248264320013
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
