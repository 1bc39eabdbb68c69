command: felis optimize configs/optimize/walk_stage26.yaml
algorithm: cmaes
generations_done: 45
evaluations_this_process: 240
wall_seconds_this_process: 308.20872376600164
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
