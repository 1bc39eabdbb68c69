# Issue 17, Fig. 4: NSGA-II on the paper's two objectives (eqs 28-33: F1, F2; aggregate sum over
# walk, slow and trot), started around the shipped set (stage 49's answer, whose file carries the
# search space's ranges) with a spread of 2 % of each range, on stage 49's CPG inputs. The paper's
# operators (crossover and mutation probability 0.3); 5 s episodes. Three readings of eqs 28-31
# that the scenario's `fitness:` offers (docs/model.md, Fitness), set in configs/optimize/fig4/
# (stage 49's scenarios as their base). Around stage 5's set, without them the compromise fell in
# all three patterns within 4.2 s; with the first two only, its slow walk stood still:
#  - a fall costs 2e4 per second lost (fall_gain; printed 20: a fall at 2 s cost 60, while the
#    distance penalty is 2e4 per metre short);
#  - eq 29's factor grows with the time lost (fall_factor: time_lost; the printed 1 + t_STOP/t_MAX
#    makes an early fall cheaper);
#  - F1 also counts the footfall phase error, 2e4 per cycle (phase_gain; 1.5 cycles without a
#    stride), so a pattern that does not step costs as much as 1.5 m of distance.
# The compromise (best.yaml) is the member nearest the ideal point among the front members that
# reach 0.15 m/s in all three patterns (compromise.min_steady_speed; issue 17's floor for the slow
# walk): without the floor it stepped in place around stages 15, 30 and 34, because F2 falls as the
# cat slows (docs/optimize.md, "The compromise").
# `felis figures` draws Fig. 4 from the record with the most generations under
# results/optimization/ (this one: 65 files).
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
  - fig4/walk.yaml
  - fig4/slow.yaml
  - fig4/trot.yaml
parameters: ../../results/optimization/walk_stage49/best.yaml
compromise:
  min_steady_speed: 0.15
