# Stage 34: stage 30's trot (its CPG input and configs/models/cat_walking_ef2.yaml) with the contact
# solver at 20 iterations (docs/performance.md, "Solver iterations": 10 leave the contacts unconverged).
base: ../../../results/optimization/walk_stage30/best_scenarios/trot.yaml
physics:
  solver_iterations: 20
