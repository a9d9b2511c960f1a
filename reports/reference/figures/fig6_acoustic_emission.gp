# fig6_acoustic_emission: made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot fig6_acoustic_emission.gp
if (!exists('out')) out = 'fig6_acoustic_emission.png'
set terminal pngcairo size 1400,1040 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot layout 2,2 title "Fig. 6  AE rate (events per 20 steps) and cumulative AE against ε_a; dashed line and circle: peak ε_c"
set xlabel 'ε_a (10^{-3})'
set ylabel 'AE rate (events / 20 steps)'
set y2label 'cumulative AE (events)'
set ytics nomirror
set y2tics
set yrange [0:*]
set y2range [0:*]
set offsets 0, 0, graph 0.1, 0
set key top left box opaque font ',10'
set grid lc rgb '#eeeeee'
set xrange [0:2.7]
set title "(a) scheme 1, m = 2.5"
set arrow 1 from 1.2657, graph 0 to 1.2657, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'
plot 'fig6_scheme1.dat' using 1:2 with impulses lw 2 lc rgb '#0072b2' title 'AE rate', \
     '' using 1:3 axes x1y2 with lines lw 2.5 lc rgb '#d62728' title 'cumulative AE', \
     'fig6_peaks.dat' every ::0::0 using 1:2 axes x1y2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'peak ε_c'
set xrange [0:2.7]
set title "(b) scheme 2, m = 3"
set arrow 1 from 1.3806, graph 0 to 1.3806, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'
plot 'fig6_scheme2.dat' using 1:2 with impulses lw 2 lc rgb '#0072b2' title 'AE rate', \
     '' using 1:3 axes x1y2 with lines lw 2.5 lc rgb '#d62728' title 'cumulative AE', \
     'fig6_peaks.dat' every ::1::1 using 1:2 axes x1y2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'peak ε_c'
set xrange [0:2.7]
set title "(c) scheme 3, m = 4"
set arrow 1 from 1.5699, graph 0 to 1.5699, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'
plot 'fig6_scheme3.dat' using 1:2 with impulses lw 2 lc rgb '#0072b2' title 'AE rate', \
     '' using 1:3 axes x1y2 with lines lw 2.5 lc rgb '#d62728' title 'cumulative AE', \
     'fig6_peaks.dat' every ::2::2 using 1:2 axes x1y2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'peak ε_c'
set xrange [0:2.7]
set title "(d) scheme 4, m = 5"
set arrow 1 from 1.6797, graph 0 to 1.6797, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'
plot 'fig6_scheme4.dat' using 1:2 with impulses lw 2 lc rgb '#0072b2' title 'AE rate', \
     '' using 1:3 axes x1y2 with lines lw 2.5 lc rgb '#d62728' title 'cumulative AE', \
     'fig6_peaks.dat' every ::3::3 using 1:2 axes x1y2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'peak ε_c'
unset multiplot

unset output
