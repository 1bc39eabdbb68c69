command: felis optimize configs/optimize/walks_heave.yaml
algorithm: cmaes
generations_done: 20
evaluations_this_process: 336
wall_seconds_this_process: 644.5913360870036
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
