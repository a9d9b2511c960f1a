# fig5_failure_maps: made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot fig5_failure_maps.gp
if (!exists('out')) out = 'fig5_failure_maps.png'
set terminal pngcairo size 1440,770 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot title "Fig. 5  Final failure maps (ε_a at the end of the run), at the particles' initial positions"
set size ratio -1
set xrange [0:50]
set yrange [0:100]
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set xtics 10 out nomirror
set ytics 20 out nomirror
unset key
set object 10 rect from screen 0.32639, screen 0.01948 to screen 0.33750, screen 0.03766 fc rgb '#d9d9d9' fs solid 1.0 border lc rgb '#777777'
set label 10 'intact' at screen 0.34306, screen 0.02857 left
set object 11 rect from screen 0.45833, screen 0.01948 to screen 0.46944, screen 0.03766 fc rgb '#0072b2' fs solid 1.0 border lc rgb '#777777'
set label 11 'tensile-failed' at screen 0.47500, screen 0.02857 left
set object 12 rect from screen 0.59028, screen 0.01948 to screen 0.60139, screen 0.03766 fc rgb '#d62728' fs solid 1.0 border lc rgb '#777777'
set label 12 'shear-failed' at screen 0.60694, screen 0.02857 left
set title "(a) scheme 1, m = 2.5\nshear 860, tensile 69"
set lmargin at screen 0.05208
set rmargin at screen 0.23958
set tmargin at screen 0.84416
set bmargin at screen 0.14286
plot 'fig5_scheme1.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
unset object
unset label
set title "(b) scheme 2, m = 3\nshear 709, tensile 33"
set lmargin at screen 0.30208
set rmargin at screen 0.48958
set tmargin at screen 0.84416
set bmargin at screen 0.14286
plot 'fig5_scheme2.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(c) scheme 3, m = 4\nshear 601, tensile 71"
set lmargin at screen 0.55208
set rmargin at screen 0.73958
set tmargin at screen 0.84416
set bmargin at screen 0.14286
plot 'fig5_scheme3.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(d) scheme 4, m = 5\nshear 500, tensile 102"
set lmargin at screen 0.80208
set rmargin at screen 0.98958
set tmargin at screen 0.84416
set bmargin at screen 0.14286
plot 'fig5_scheme4.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
unset multiplot

unset output
