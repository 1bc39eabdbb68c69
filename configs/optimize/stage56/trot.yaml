# Stage 56: the trot of trot_liftoffs2's answer (its CPG input; stage 49's trot file otherwise).
base: ../../../results/optimization/trot_liftoffs2/best_scenarios/trot.yaml
