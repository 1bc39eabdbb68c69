command: felis optimize configs/optimize/walk_stage28.yaml
algorithm: cmaes
generations_done: 8
evaluations_this_process: 144
wall_seconds_this_process: 1055.284082801998
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
