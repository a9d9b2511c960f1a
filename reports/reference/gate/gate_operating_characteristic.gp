# gate_operating_characteristic: the gate section of rocksph's report (verification/report/gate_report.cpp).
# Re-run: gnuplot gate_operating_characteristic.gp
if (!exists('out')) out = 'gate_operating_characteristic.png'
set terminal pngcairo size 1000,700 enhanced font 'Sans,11'
set encoding utf8
set output out
set title 'rocksph gate at 16 seeds: P(outcome) per cell against the true shift'
set xlabel 'true shift / the cell''s margin'
set ylabel 'probability'
set termoption noenhanced
set yrange [-0.02:1.02]
set xrange [0:2]
set grid lc rgb '#dddddd'
set key below box
plot for [i=0:27] 'gate_oc.dat' index i using 1:2 with lines lc rgb '#c0392b' lw 1 title (i == 0 ? 'detected, failing (changed or beyond_margin): each of the 28 cells' : ''), \
     for [i=0:27] 'gate_oc.dat' index i using 1:4 with lines lc rgb '#2471a3' lw 1 title (i == 0 ? 'equivalent: each cell' : ''), \
     for [i=0:27] 'gate_oc.dat' index i using 1:3 with lines lc rgb '#7d8c8d' dt 2 lw 1 title (i == 0 ? 'shifted_within_margin: each cell' : '')

unset output
