# Walking study, part 3, round 5: round 4's params_best.yaml with the RG extensor drive of VA and EE
# free (G_RG_VA, G_RG_EE in [0, 1.5], starting at 0.3: params_round4_rg.yaml); 65 free parameters.
#   build/felis optimize configs/experiments/study3/optimize_round5.yaml --threads 2 --out DIR
name: study3_round5
population: 64
generations: 100
seed: 1
duration: 8.0
initial_spread: 0.1
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: sum
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_round4_rg.yaml
problem: episodes
