# fig4_failure_sequence: made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot fig4_failure_sequence.gp
if (!exists('out')) out = 'fig4_failure_sequence.png'
set terminal pngcairo size 1800,670 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot title "Fig. 4  Failure sequence of scheme 4, m = 5: particles failed by each stage, in the mode of their AE event, at their initial positions"
set size ratio -1
set xrange [0:50]
set yrange [0:100]
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set xtics 10 out nomirror
set ytics 20 out nomirror
unset key
set object 10 rect from screen 0.36111, screen 0.02239 to screen 0.37000, screen 0.04328 fc rgb '#d9d9d9' fs solid 1.0 border lc rgb '#777777'
set label 10 'intact' at screen 0.37444, screen 0.03284 left
set object 11 rect from screen 0.46667, screen 0.02239 to screen 0.47556, screen 0.04328 fc rgb '#0072b2' fs solid 1.0 border lc rgb '#777777'
set label 11 'tensile-failed' at screen 0.48000, screen 0.03284 left
set object 12 rect from screen 0.57222, screen 0.02239 to screen 0.58111, screen 0.04328 fc rgb '#d62728' fs solid 1.0 border lc rgb '#777777'
set label 12 'shear-failed' at screen 0.58556, screen 0.03284 left
set title "(a) first failure\nε_a = 0.403×10^{-3}, step 1344\n1 failed"
set lmargin at screen 0.04167
set rmargin at screen 0.15833
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_a.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
unset object
unset label
set title "(b) pre-peak\nε_a = 1.506×10^{-3}, step 5020\n23 failed"
set lmargin at screen 0.20833
set rmargin at screen 0.32500
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_b.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(c) pre-peak\nε_a = 1.628×10^{-3}, step 5428\n46 failed"
set lmargin at screen 0.37500
set rmargin at screen 0.49167
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_c.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(d) peak σ_c\nε_a = 1.680×10^{-3}, step 5599\n68 failed"
set lmargin at screen 0.54167
set rmargin at screen 0.65833
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_d.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(e) post-peak\nε_a = 1.770×10^{-3}, step 5899\n336 failed"
set lmargin at screen 0.70833
set rmargin at screen 0.82500
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_e.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
set title "(f) end of run\nε_a = 2.700×10^{-3}, step 9000\n602 failed"
set lmargin at screen 0.87500
set rmargin at screen 0.99167
set tmargin at screen 0.79104
set bmargin at screen 0.16418
plot 'fig4_f.dat' index 0 using 1:2:(0.515):(0.515) with boxxyerror fs solid 1.0 noborder lc rgb '#d9d9d9' notitle, \
     '' index 1 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#0072b2' notitle, \
     '' index 2 using 1:2:(0.5):(0.5) with boxxyerror fs solid 1.0 noborder lc rgb '#d62728' notitle
unset multiplot

unset output
