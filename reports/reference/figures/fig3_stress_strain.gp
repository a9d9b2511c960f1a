# fig3_stress_strain: made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot fig3_stress_strain.gp
if (!exists('out')) out = 'fig3_stress_strain.png'
set terminal pngcairo size 1100,760 enhanced font 'Sans,11'
set encoding utf8
set output out
set title "Fig. 3  Axial stress σ_a against axial strain ε_a (peaks marked)"
set xlabel 'ε_a (10^{-3})'
set ylabel 'σ_a (MPa)'
set grid lc rgb '#dddddd'
set key top left box opaque
set xrange [0:2.7]
plot 'fig3_scheme1.dat' using 1:2 with lines lw 2.5 dt 1 lc rgb '#0072b2' title "m = 2.5 (scheme 1)", \
     'fig3_peaks.dat' every ::0::0 using 1:2 with points pt 7 ps 1.6 lc rgb '#0072b2' notitle, \
     'fig3_scheme2.dat' using 1:2 with lines lw 2.5 dt 2 lc rgb '#e69f00' title "m = 3 (scheme 2)", \
     'fig3_peaks.dat' every ::1::1 using 1:2 with points pt 7 ps 1.6 lc rgb '#e69f00' notitle, \
     'fig3_scheme3.dat' using 1:2 with lines lw 2.5 dt 4 lc rgb '#009e73' title "m = 4 (scheme 3)", \
     'fig3_peaks.dat' every ::2::2 using 1:2 with points pt 7 ps 1.6 lc rgb '#009e73' notitle, \
     'fig3_scheme4.dat' using 1:2 with lines lw 2.5 dt 5 lc rgb '#cc0000' title "m = 5 (scheme 4)", \
     'fig3_peaks.dat' every ::3::3 using 1:2 with points pt 7 ps 1.6 lc rgb '#cc0000' notitle, \
     keyentry with points pt 7 ps 1.6 lc rgb 'black' title 'peak (ε_c, σ_c)', \
     'fig3_fig4_stages.dat' using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb 'black' title "Fig. 4 stages a_1-f_1 (scheme 4)", \
     '' using 1:2:3 with labels offset char 0.9,0.9 notitle

unset output
