# the solution-verification section of rocksph's report (verification/report/convergence_report.cpp).
# Re-run: gnuplot convergence_elastic.gp
if (!exists('out')) out = 'convergence_elastic.png'
set terminal pngcairo size 1500,500 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot layout 1,3
set logscale x 2
set xlabel 'dx (mm)'
set ylabel 'measured / continuum'
set grid lc rgb '#dddddd'
set termoption noenhanced
set key bottom right font ',9'
set title 'bar_wave_speed'
plot 'convergence_elastic.dat' index 1 using 1:2 with linespoints lw 2 title 'h/dx 1.2, plain', \
     'convergence_elastic.dat' index 4 using 1:2 with linespoints lw 2 title 'h/dx 1.2, corrected', \
     'convergence_elastic.dat' index 7 using 1:2 with linespoints lw 2 title 'h/dx 1.5, plain', \
     'convergence_elastic.dat' index 10 using 1:2 with linespoints lw 2 title 'h/dx 1.5, corrected', \
     'convergence_elastic.dat' index 13 using 1:2 with linespoints lw 2 title 'h/dx 2, plain', \
     'convergence_elastic.dat' index 16 using 1:2 with linespoints lw 2 title 'h/dx 2, corrected', 1 with lines dt 2 lc rgb 'black' title 'continuum'
set title 'modulus'
plot 'convergence_elastic.dat' index 2 using 1:2 with linespoints lw 2 title 'h/dx 1.2, plain', \
     'convergence_elastic.dat' index 5 using 1:2 with linespoints lw 2 title 'h/dx 1.2, corrected', \
     'convergence_elastic.dat' index 8 using 1:2 with linespoints lw 2 title 'h/dx 1.5, plain', \
     'convergence_elastic.dat' index 11 using 1:2 with linespoints lw 2 title 'h/dx 1.5, corrected', \
     'convergence_elastic.dat' index 14 using 1:2 with linespoints lw 2 title 'h/dx 2, plain', \
     'convergence_elastic.dat' index 17 using 1:2 with linespoints lw 2 title 'h/dx 2, corrected', 1 with lines dt 2 lc rgb 'black' title 'continuum'
set title 'p_wave_speed'
plot 'convergence_elastic.dat' index 0 using 1:2 with linespoints lw 2 title 'h/dx 1.2, plain', \
     'convergence_elastic.dat' index 3 using 1:2 with linespoints lw 2 title 'h/dx 1.2, corrected', \
     'convergence_elastic.dat' index 6 using 1:2 with linespoints lw 2 title 'h/dx 1.5, plain', \
     'convergence_elastic.dat' index 9 using 1:2 with linespoints lw 2 title 'h/dx 1.5, corrected', \
     'convergence_elastic.dat' index 12 using 1:2 with linespoints lw 2 title 'h/dx 2, plain', \
     'convergence_elastic.dat' index 15 using 1:2 with linespoints lw 2 title 'h/dx 2, corrected', 1 with lines dt 2 lc rgb 'black' title 'continuum'
unset multiplot

unset output
