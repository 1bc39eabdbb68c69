# Pareto fronts by generation (cf. paper Fig. 4)
# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:
#   gnuplot fig4_pareto.gp
if (!exists("out")) out = 'fig4_pareto.png'
set terminal pngcairo size 1200,800 font 'Sans,12' noenhanced butt linewidth 1.500000
set output out
set datafile separator comma
set datafile columnheaders
set grid lc rgb '#d0d0d0'
set key top right opaque box lc rgb '#c0c0c0'
set title 'Pareto fronts by generation (cf. paper Fig. 4)'
set xlabel 'F1: stimulation + fall + distance penalty (Eq. 28)'
set ylabel 'F2: torso oscillation (Eq. 29)'
set key top right
plot 'data/pareto_gen_0000.csv' using "F1":"F2" with points pt 7 ps 1.2 lc rgb '#a0bef0' title 'generation 0', \
     'data/pareto_gen_0016.csv' using "F1":"F2" with points pt 7 ps 1.2 lc rgb '#7d98d9' title 'generation 16', \
     'data/pareto_gen_0032.csv' using "F1":"F2" with points pt 7 ps 1.2 lc rgb '#5a73c3' title 'generation 32', \
     'data/pareto_gen_0048.csv' using "F1":"F2" with points pt 7 ps 1.2 lc rgb '#374dac' title 'generation 48', \
     'data/pareto_gen_0064.csv' using "F1":"F2" with points pt 7 ps 1.2 lc rgb '#142896' title 'generation 64'
unset multiplot
unset output
