command: felis optimize walk_stage36.yaml
algorithm: cmaes
generations_done: 8
evaluations_this_process: 144
wall_seconds_this_process: 2620.356228353994
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
