command: felis optimize configs/optimize/walk_stage32.yaml
algorithm: cmaes
generations_done: 12
evaluations_this_process: 208
wall_seconds_this_process: 4941.442800926001
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
