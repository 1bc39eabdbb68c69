# Walking study (docs/history/walking-study.md, experiment 2): NSGA-II on the walk pattern only, with the ten
# S0 baselines free, C_BFP_s and C_EE widened down to 0, EE on its own symbols (G_EE_F free) and
# G_WF_F free; readings: eq 9 negative, ee_symbols own (configs/params/explore_free_s0.yaml).
name: study_walk_free_s0
population: 32
generations: 15
seed: 1
duration: 5.0
crossover:
  probability: 0.3
  distribution_index: 10
mutation:
  probability: 0.3
  distribution_index: 50
aggregate: sum
scenarios: [../walk.yaml]
parameters: ../params/explore_free_s0.yaml
problem: episodes
