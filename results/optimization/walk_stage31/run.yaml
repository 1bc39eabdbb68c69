command: felis optimize configs/optimize/walk_stage31.yaml
algorithm: cmaes
generations_done: 12
evaluations_this_process: 208
wall_seconds_this_process: 1487.3849925660033
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
