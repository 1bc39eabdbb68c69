# Torso acceleration and speed (cf. paper Fig. 7)
# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:
#   gnuplot fig7_torso.gp
if (!exists("out")) out = 'fig7_torso.png'
set terminal pngcairo size 1800,800 font 'Sans,12' noenhanced butt linewidth 1.500000
set output out
set datafile separator comma
set datafile columnheaders
set grid lc rgb '#d0d0d0'
set key top right opaque box lc rgb '#c0c0c0'
set multiplot layout 2,3 columnsfirst title 'Torso acceleration and speed (cf. paper Fig. 7)' font ',14'
set title 'walk: torso acceleration'
set ylabel 'acceleration (m/s²)'
unset xlabel
plot 'data/walk.csv' using "t":"torso_ax" with lines lc rgb '#1f77b4' title 'forward a_x', \
     'data/walk.csv' using "t":"torso_az" with lines lc rgb '#d62728' title 'vertical a_z'
set title 'walk: forward speed'
set ylabel 'speed v_x (m/s)'
set xlabel 'time (s)'
plot 'data/walk.csv' using "t":"torso_vx" with lines lc rgb '#2ca02c' title 'v_x'
set title 'slow: torso acceleration'
set ylabel 'acceleration (m/s²)'
unset xlabel
plot 'data/slow.csv' using "t":"torso_ax" with lines lc rgb '#1f77b4' title 'forward a_x', \
     'data/slow.csv' using "t":"torso_az" with lines lc rgb '#d62728' title 'vertical a_z'
set title 'slow: forward speed'
set ylabel 'speed v_x (m/s)'
set xlabel 'time (s)'
plot 'data/slow.csv' using "t":"torso_vx" with lines lc rgb '#2ca02c' title 'v_x'
set title 'trot: torso acceleration'
set ylabel 'acceleration (m/s²)'
unset xlabel
plot 'data/trot.csv' using "t":"torso_ax" with lines lc rgb '#1f77b4' title 'forward a_x', \
     'data/trot.csv' using "t":"torso_az" with lines lc rgb '#d62728' title 'vertical a_z'
set title 'trot: forward speed'
set ylabel 'speed v_x (m/s)'
set xlabel 'time (s)'
plot 'data/trot.csv' using "t":"torso_vx" with lines lc rgb '#2ca02c' title 'v_x'
unset multiplot
unset output
