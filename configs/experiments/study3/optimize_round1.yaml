# Walking study, part 3, round 1: NSGA-II over the 63 parameters of study2, around its best set with
# swing_end: burst (params_start.yaml), on the splayed cat (cat_splay.yaml); each individual runs the
# three patterns, F1 and F2 summed. Ran with the scenarios' earlier fitness: phase_gain 10000,
# desired_distance not scaled, min_swing 0.04 (results/optimization/study3/README.md).
#   build/felis optimize configs/experiments/study3/optimize_round1.yaml --threads 2 --out DIR
name: study3_round1
population: 64
generations: 100
seed: 1
duration: 5.0
initial_spread: 0.15
crossover: {probability: 0.3, distribution_index: 10}
mutation: {probability: 0.3, distribution_index: 50}
aggregate: sum
scenarios: [walk.yaml, slow.yaml, trot.yaml]
parameters: params_start.yaml
problem: episodes
