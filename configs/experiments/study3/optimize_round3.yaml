# Walking study, part 3, round 3: around round 2's best (params_round2.yaml), with the scenarios as
# committed (phase_gain 20000, min_swing 0.1, scale_desired_distance).
#   build/felis optimize configs/experiments/study3/optimize_round3.yaml --threads 2 --out DIR
name: study3_round3
population: 64
generations: 120
seed: 1
duration: 8.0
initial_spread: 0.1
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: sum
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_round2.yaml
problem: episodes
