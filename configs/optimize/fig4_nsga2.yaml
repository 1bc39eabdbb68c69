# Issue 17, Fig. 4: NSGA-II on the paper's two objectives (eqs 28-33: F1, F2; aggregate sum over
# walk, slow and trot), started around the shipped set (stage 5's answer, whose file carries the
# search space's ranges) with a spread of 2 % of each range, on stage 5's CPG inputs. The paper's
# operators (crossover and mutation probability 0.3); 5 s episodes. `felis figures` draws Fig. 4
# from the record with the most generations under results/optimization/ (this one: 65 files).
#   felis optimize configs/optimize/fig4_nsga2.yaml [--threads N] [--resume]
# Keys and defaults: docs/optimize.md.
name: fig4_nsga2
algorithm: nsga2
objective: paper
population: 32
generations: 64
seed: 4
initial_spread: 0.02
duration: 5.0
crossover:
  probability: 0.3
mutation:
  probability: 0.3
aggregate: sum
scenarios:
  - ../../results/optimization/walk_stage5/best_scenarios/walk.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/slow.yaml
  - ../../results/optimization/walk_stage5/best_scenarios/trot.yaml
parameters: ../../results/optimization/walk_stage5/best.yaml
