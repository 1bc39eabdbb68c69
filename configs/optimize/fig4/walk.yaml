# Stage 49's walk (its CPG input) with the fitness readings of configs/optimize/fig4_nsga2.yaml.
base: ../../../results/optimization/walk_stage49/best_scenarios/walk.yaml
fitness:
  fall_gain: 20000          # per second lost (eq 31 prints 20)
  fall_factor: time_lost    # eq 29's factor grows with the time lost (printed: 1 + t_STOP/t_MAX)
  phase_gain: 20000         # ours: F1 += 2e4 x the footfall phase error (1.5 without a stride)
