command: felis optimize configs/optimize/walk_stage11.yaml
algorithm: cmaes
generations_done: 50
evaluations_this_process: 816
wall_seconds_this_process: 954.4057998259996
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
