command: felis optimize walk_stage33.yaml
algorithm: cmaes
generations_done: 10
evaluations_this_process: 110
wall_seconds_this_process: 537.5083230230011
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
