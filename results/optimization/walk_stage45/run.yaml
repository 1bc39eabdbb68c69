command: felis optimize configs/optimize/walk_stage45.yaml
algorithm: cmaes
generations_done: 36
evaluations_this_process: 592
wall_seconds_this_process: 1962.3967112080009
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
