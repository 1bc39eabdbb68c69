# Pattern-formation signals per leg (cf. paper Fig. 5)
# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:
#   gnuplot fig5_pf_input.gp
if (!exists("out")) out = 'fig5_pf_input.png'
set terminal pngcairo size 1800,800 font 'Sans,12' noenhanced butt linewidth 1.500000
set output out
set datafile separator comma
set datafile columnheaders
set grid lc rgb '#d0d0d0'
set key top right opaque box lc rgb '#c0c0c0'
set multiplot layout 2,3 columnsfirst title 'Pattern-formation signals per leg (cf. paper Fig. 5)' font ',14'
set title 'walk: forelimb (LF, RF)'
set ylabel 'PF output'
set key outside right top
unset xlabel
plot 'data/walk.csv' using "t":"LF_pf1" with lines lc rgb '#1f77b4' title 'LF pf1', \
     'data/walk.csv' using "t":"LF_pf2" with lines lc rgb '#d62728' title 'LF pf2', \
     'data/walk.csv' using "t":"LF_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LF RG', \
     'data/walk.csv' using "t":"RF_pf1" with lines lc rgb '#2ca02c' title 'RF pf1', \
     'data/walk.csv' using "t":"RF_pf2" with lines lc rgb '#9467bd' title 'RF pf2', \
     'data/walk.csv' using "t":"RF_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RF RG'
set title 'walk: hindlimb (LH, RH)'
set ylabel 'PF output'
set key outside right top
set xlabel 'time (s)'
plot 'data/walk.csv' using "t":"LH_pf1" with lines lc rgb '#1f77b4' title 'LH pf1', \
     'data/walk.csv' using "t":"LH_pf2" with lines lc rgb '#d62728' title 'LH pf2', \
     'data/walk.csv' using "t":"LH_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LH RG', \
     'data/walk.csv' using "t":"RH_pf1" with lines lc rgb '#2ca02c' title 'RH pf1', \
     'data/walk.csv' using "t":"RH_pf2" with lines lc rgb '#9467bd' title 'RH pf2', \
     'data/walk.csv' using "t":"RH_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RH RG'
set title 'slow: forelimb (LF, RF)'
set ylabel 'PF output'
set key outside right top
unset xlabel
plot 'data/slow.csv' using "t":"LF_pf1" with lines lc rgb '#1f77b4' title 'LF pf1', \
     'data/slow.csv' using "t":"LF_pf2" with lines lc rgb '#d62728' title 'LF pf2', \
     'data/slow.csv' using "t":"LF_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LF RG', \
     'data/slow.csv' using "t":"RF_pf1" with lines lc rgb '#2ca02c' title 'RF pf1', \
     'data/slow.csv' using "t":"RF_pf2" with lines lc rgb '#9467bd' title 'RF pf2', \
     'data/slow.csv' using "t":"RF_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RF RG'
set title 'slow: hindlimb (LH, RH)'
set ylabel 'PF output'
set key outside right top
set xlabel 'time (s)'
plot 'data/slow.csv' using "t":"LH_pf1" with lines lc rgb '#1f77b4' title 'LH pf1', \
     'data/slow.csv' using "t":"LH_pf2" with lines lc rgb '#d62728' title 'LH pf2', \
     'data/slow.csv' using "t":"LH_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LH RG', \
     'data/slow.csv' using "t":"RH_pf1" with lines lc rgb '#2ca02c' title 'RH pf1', \
     'data/slow.csv' using "t":"RH_pf2" with lines lc rgb '#9467bd' title 'RH pf2', \
     'data/slow.csv' using "t":"RH_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RH RG'
set title 'trot: forelimb (LF, RF)'
set ylabel 'PF output'
set key outside right top
unset xlabel
plot 'data/trot.csv' using "t":"LF_pf1" with lines lc rgb '#1f77b4' title 'LF pf1', \
     'data/trot.csv' using "t":"LF_pf2" with lines lc rgb '#d62728' title 'LF pf2', \
     'data/trot.csv' using "t":"LF_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LF RG', \
     'data/trot.csv' using "t":"RF_pf1" with lines lc rgb '#2ca02c' title 'RF pf1', \
     'data/trot.csv' using "t":"RF_pf2" with lines lc rgb '#9467bd' title 'RF pf2', \
     'data/trot.csv' using "t":"RF_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RF RG'
set title 'trot: hindlimb (LH, RH)'
set ylabel 'PF output'
set key outside right top
set xlabel 'time (s)'
plot 'data/trot.csv' using "t":"LH_pf1" with lines lc rgb '#1f77b4' title 'LH pf1', \
     'data/trot.csv' using "t":"LH_pf2" with lines lc rgb '#d62728' title 'LH pf2', \
     'data/trot.csv' using "t":"LH_rg" with lines dt 2 lw 1 lc rgb '#1f77b4' title 'LH RG', \
     'data/trot.csv' using "t":"RH_pf1" with lines lc rgb '#2ca02c' title 'RH pf1', \
     'data/trot.csv' using "t":"RH_pf2" with lines lc rgb '#9467bd' title 'RH pf2', \
     'data/trot.csv' using "t":"RH_rg" with lines dt 2 lw 1 lc rgb '#2ca02c' title 'RH RG'
unset multiplot
unset output
