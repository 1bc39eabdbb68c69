# felis optimize: NSGA-II over the controller parameters, as in the paper (Saputra et al.,
# section IV: 128 individuals, 200 generations, crossover and mutation probability 0.3, 5 s episodes).
#   felis optimize configs/optimize.yaml [--out DIR] [--threads N] [--resume] [--set key=value]
# Outputs (default results/optimization/<name>/): generations/gen_NNNN.csv, pareto.csv, best.yaml,
# optimize.log, checkpoint.bin. Every key and its default: docs/optimize.md.
name: paper
population: 128      # individuals; NSGA-II needs a multiple of 4, at least 8 (paper: 128)
generations: 200     # generations after the initial population (paper: 200; its conclusion says 500)
seed: 1              # same seed -> same result, byte for byte, at any --threads
duration: 5.0        # s, episode length, replaces each scenario's own (paper: 5 s = 1000 cycles of 5 ms)
crossover:
  probability: 0.3         # SBX crossover probability, in [0, 1) (paper: 0.3)
  distribution_index: 10   # SBX eta_c, in [1, 100) (not in the paper; pagmo's default)
mutation:
  probability: 0.3         # polynomial mutation probability per variable, in [0, 1] (paper: 0.3)
  distribution_index: 50   # eta_m, in [1, 100) (not in the paper; pagmo's default)
aggregate: sum       # sum | worst: how the scenarios' (F1, F2) combine (docs/optimize.md)
scenarios: [walk.yaml, slow.yaml, trot.yaml]   # each individual runs all three patterns
parameters: params/paper.yaml                  # the parameter set: entries with a `range` are free (Table I)
problem: episodes    # episodes | zdt1 (analytic test problem, no simulator)
