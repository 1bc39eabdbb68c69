command: felis optimize configs/optimize/walk_stage62.yaml
algorithm: cmaes
generations_done: 20
evaluations_this_process: 336
wall_seconds_this_process: 662.4032469449994
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
