command: felis optimize configs/optimize/walk_stage21.yaml
algorithm: cmaes
generations_done: 16
evaluations_this_process: 272
wall_seconds_this_process: 952.8334070750025
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
