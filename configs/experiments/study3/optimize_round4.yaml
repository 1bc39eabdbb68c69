# Walking study, part 3, round 4: swing_posture: held, from round 3's best with every lambda and its
# range scaled by 0.4 (params_round3_held.yaml); the scenarios as committed. Its front's row 1
# (lowest-but-one F1) is params_best.yaml, row 4 params_walk_only.yaml.
#   build/felis optimize configs/experiments/study3/optimize_round4.yaml --threads 2 --out DIR
name: study3_round4
population: 64
generations: 100
seed: 1
duration: 8.0
initial_spread: 0.15
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: sum
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_round3_held.yaml
problem: episodes
