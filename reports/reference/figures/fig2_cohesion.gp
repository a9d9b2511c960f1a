# fig2_cohesion: made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot fig2_cohesion.gp
if (!exists('out')) out = 'fig2_cohesion.png'
set terminal pngcairo size 1520,560 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot title "Fig. 2  Cohesion c of each scheme: one uniform field, Weibull shape m (common colour scale)"
set size ratio -1
set xrange [0:50]
set yrange [0:100]
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set xtics 10 out nomirror
set ytics 20 out nomirror
set cblabel 'c (MPa)' offset char 1.5, 0
set cbrange [0:82]
set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')
set colorbox vertical user origin graph 1.04, graph 0 size graph 0.06, graph 1
set lmargin at screen 0.04605
set rmargin at screen 0.18092
set tmargin at screen 0.85714
set bmargin at screen 0.12500
set title "(b) scheme 1, m = 2.5"
plot 'fig2_scheme1.dat' using 1:2:3 with image notitle
set lmargin at screen 0.29605
set rmargin at screen 0.43092
set tmargin at screen 0.85714
set bmargin at screen 0.12500
set title "(c) scheme 2, m = 3"
plot 'fig2_scheme2.dat' using 1:2:3 with image notitle
set lmargin at screen 0.54605
set rmargin at screen 0.68092
set tmargin at screen 0.85714
set bmargin at screen 0.12500
set title "(d) scheme 3, m = 4"
plot 'fig2_scheme3.dat' using 1:2:3 with image notitle
set lmargin at screen 0.79605
set rmargin at screen 0.93092
set tmargin at screen 0.85714
set bmargin at screen 0.12500
set title "(e) scheme 4, m = 5"
plot 'fig2_scheme4.dat' using 1:2:3 with image notitle
unset multiplot

unset output
