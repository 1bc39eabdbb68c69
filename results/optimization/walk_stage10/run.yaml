command: felis optimize configs/optimize/walk_stage10.yaml
algorithm: cmaes
generations_done: 50
evaluations_this_process: 816
wall_seconds_this_process: 897.802079862
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
