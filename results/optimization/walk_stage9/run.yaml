command: felis optimize configs/optimize/walk_stage9.yaml --set generations=60
algorithm: cmaes
generations_done: 60
evaluations_this_process: 480
wall_seconds_this_process: 585.9140667080001
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
