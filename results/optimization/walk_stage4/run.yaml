command: felis optimize configs/optimize/walk_stage4.yaml
algorithm: cmaes
generations_done: 60
evaluations_this_process: 976
wall_seconds_this_process: 1101.1911748229995
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
