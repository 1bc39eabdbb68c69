# Muscle torque per joint (cf. paper Fig. 8)
# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:
#   gnuplot fig8_torque.gp
if (!exists("out")) out = 'fig8_torque.png'
set terminal pngcairo size 1800,880 font 'Sans,12' noenhanced butt linewidth 1.500000
set output out
set datafile separator comma
set datafile columnheaders
set grid lc rgb '#d0d0d0'
set key top right opaque box lc rgb '#c0c0c0'
set multiplot layout 4,3 columnsfirst title 'Muscle torque per joint (cf. paper Fig. 8)' font ',14'
set title 'walk: LF'
set ylabel 'LF torque (N m)'
unset xlabel
plot 'data/walk.csv' using "t":"LF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/walk.csv' using "t":"LF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/walk.csv' using "t":"LF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'walk: RF'
set ylabel 'RF torque (N m)'
unset xlabel
plot 'data/walk.csv' using "t":"RF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/walk.csv' using "t":"RF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/walk.csv' using "t":"RF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'walk: LH'
set ylabel 'LH torque (N m)'
unset xlabel
plot 'data/walk.csv' using "t":"LH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/walk.csv' using "t":"LH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/walk.csv' using "t":"LH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
set title 'walk: RH'
set ylabel 'RH torque (N m)'
set xlabel 'time (s)'
plot 'data/walk.csv' using "t":"RH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/walk.csv' using "t":"RH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/walk.csv' using "t":"RH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
set title 'slow: LF'
set ylabel 'LF torque (N m)'
unset xlabel
plot 'data/slow.csv' using "t":"LF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/slow.csv' using "t":"LF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/slow.csv' using "t":"LF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'slow: RF'
set ylabel 'RF torque (N m)'
unset xlabel
plot 'data/slow.csv' using "t":"RF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/slow.csv' using "t":"RF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/slow.csv' using "t":"RF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'slow: LH'
set ylabel 'LH torque (N m)'
unset xlabel
plot 'data/slow.csv' using "t":"LH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/slow.csv' using "t":"LH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/slow.csv' using "t":"LH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
set title 'slow: RH'
set ylabel 'RH torque (N m)'
set xlabel 'time (s)'
plot 'data/slow.csv' using "t":"RH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/slow.csv' using "t":"RH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/slow.csv' using "t":"RH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
set title 'trot: LF'
set ylabel 'LF torque (N m)'
unset xlabel
plot 'data/trot.csv' using "t":"LF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/trot.csv' using "t":"LF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/trot.csv' using "t":"LF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'trot: RF'
set ylabel 'RF torque (N m)'
unset xlabel
plot 'data/trot.csv' using "t":"RF_shoulder_torque" with lines lc rgb '#1f77b4' title 'shoulder', \
     'data/trot.csv' using "t":"RF_elbow_torque" with lines lc rgb '#d62728' title 'elbow', \
     'data/trot.csv' using "t":"RF_wrist_torque" with lines lc rgb '#2ca02c' title 'wrist'
set title 'trot: LH'
set ylabel 'LH torque (N m)'
unset xlabel
plot 'data/trot.csv' using "t":"LH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/trot.csv' using "t":"LH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/trot.csv' using "t":"LH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
set title 'trot: RH'
set ylabel 'RH torque (N m)'
set xlabel 'time (s)'
plot 'data/trot.csv' using "t":"RH_hip_torque" with lines lc rgb '#1f77b4' title 'hip', \
     'data/trot.csv' using "t":"RH_knee_torque" with lines lc rgb '#d62728' title 'knee', \
     'data/trot.csv' using "t":"RH_ankle_torque" with lines lc rgb '#2ca02c' title 'ankle'
unset multiplot
unset output
