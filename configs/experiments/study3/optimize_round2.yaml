# Walking study, part 3, round 2: 8 s episodes around round 1's best (params_round1.yaml). Ran with
# the scenarios' fitness of round 2: phase_gain 10000, scale_desired_distance, min_swing 0.04.
#   build/felis optimize configs/experiments/study3/optimize_round2.yaml --threads 2 --out DIR
name: study3_round2
population: 64
generations: 120
seed: 1
duration: 8.0
initial_spread: 0.1
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: sum
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_round1.yaml
problem: episodes
