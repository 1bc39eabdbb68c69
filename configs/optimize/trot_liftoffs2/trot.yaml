# trot_liftoffs2: trot_liftoffs's answer's trot (its CPG input).
base: ../../../results/optimization/trot_liftoffs/best_scenarios/trot.yaml
