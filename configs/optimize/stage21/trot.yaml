# Stage 21: stage 15's trot at a CPG period of 0.5 s (stage 15: 0.604 s). On stage 15's set it
# trots 0.29 m/s from 5 and 12 mm and with the torso 10 % lighter, 0.13 m/s at friction 0.6.
base: ../../../results/optimization/walk_stage15/best_scenarios/trot.yaml
controller:
  cpg:
    period: 0.5
