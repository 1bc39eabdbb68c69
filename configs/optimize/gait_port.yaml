# The done-when search of issue #6 inside `felis optimize` (it replaces scripts/gait_search.py):
# CMA-ES on the cost that study4 scored, started from study4's result. Its best.yaml was shipped as
# configs/params/optimized.yaml until issue 17's stage 5 replaced it:
#   felis optimize configs/optimize/gait_port.yaml [--threads N] [--resume]
# writes results/optimization/gait_port/best.yaml (same build and seed, any thread count) with the
# gait files' CPG inputs as of commit bc12bef (they are stage 5's since). Keys: docs/optimize.md.
name: gait_port
algorithm: cmaes
objective: gait
population: 16       # 4 + 3 ln(76) for the 76 free parameters, as study4's runs (85 since issue 15 gave
                     # the second symbols of the independent Table I rows their row's range)
generations: 24
seed: 1
cmaes:
  sigma0: 0.05       # of each range, as study4's last run
duration: 12.0       # s per episode (study4: 12 s)
scenarios: [../walk.yaml, ../slow.yaml, ../trot.yaml]
parameters: ../experiments/study4/params_g3b.yaml   # the start and the search space (its ranges)
variants:            # every candidate runs every gait from both start heights
  - {start.drop_height: 0.005}
  - {start.drop_height: 0.012}
variant_aggregate: mean   # study4 scored the mean over the two heights
terms:
  - {measure: survival, weight: 100}                     # 100 x the fraction not survived
  - {measure: phase_error, tolerance: 0.06, weight: 20}  # footfalls within 0.06 cycle are free
  - {measure: steady_speed, at_least: 0.03, weight: 200} # m/s: walking forward
  - {measure: speed_order, faster: walk, slower: slow, factor: 1.25, weight: 200}
  - {measure: speed_order, faster: trot, slower: walk, factor: 1.25, weight: 200}
