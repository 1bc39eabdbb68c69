command: felis optimize configs/optimize/walk_stage9.yaml
algorithm: cmaes
generations_done: 30
evaluations_this_process: 0
wall_seconds_this_process: 0.012508269999671029
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
