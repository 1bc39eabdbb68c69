command: felis optimize configs/optimize/walk_stage5.yaml --set generations=17
algorithm: cmaes
generations_done: 17
evaluations_this_process: 0
wall_seconds_this_process: 0.015144387001782889
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
