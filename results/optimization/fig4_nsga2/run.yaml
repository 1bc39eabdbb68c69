command: felis optimize configs/optimize/fig4_nsga2.yaml
algorithm: nsga2
generations_done: 64
evaluations_this_process: 2080
wall_seconds_this_process: 293.10862406199885
evaluator: threads 2
machine: AMD EPYC, 2 hardware threads, 24 GiB, host vm
