# Walking study, part 2: NSGA-II over 63 parameters around params_start.yaml, each individual on
# the three patterns, worst of three; fitness: fall_gain 5000 /s, desired_distance 2 m (the scenarios).
#   build/felis optimize configs/experiments/study2/optimize.yaml --threads 2 --out DIR
name: study2
population: 64
generations: 100
seed: 1
duration: 5.0
initial_spread: 0.15
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: worst
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_start.yaml
problem: episodes
