command: felis optimize configs/optimize/trot_liftoffs2.yaml
algorithm: cmaes
generations_done: 30
evaluations_this_process: 496
wall_seconds_this_process: 349.1534684049984
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
