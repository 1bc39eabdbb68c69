# Snapshots of each gait (cf. paper Fig. 6)
# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:
#   gnuplot fig6_snapshots.gp
if (!exists("out")) out = 'fig6_snapshots.png'
set terminal pngcairo size 2596,924 font 'Sans,12' noenhanced butt linewidth 1.500000
set output out
set datafile separator comma
set datafile columnheaders
set grid lc rgb '#d0d0d0'
set key top right opaque box lc rgb '#c0c0c0'
set multiplot layout 3,1 title 'Snapshots of each gait (cf. paper Fig. 6)' font ',14'
unset grid
unset border
unset tics
unset key
set size ratio -1
set lmargin 0
set rmargin 0
set bmargin 0
set tmargin 2
set xrange [-0.5:2596-0.5]
set yrange [-0.5:248-0.5]
set title 'walk'
plot 'data/walk_snapshots.png' binary filetype=png with rgbimage
set title 'slow'
plot 'data/slow_snapshots.png' binary filetype=png with rgbimage
set title 'trot'
plot 'data/trot_snapshots.png' binary filetype=png with rgbimage
unset multiplot
unset output
