# the solution-verification section of rocksph's report (verification/report/convergence_report.cpp).
# Re-run: gnuplot convergence_failure.gp
if (!exists('out')) out = 'convergence_failure.png'
set terminal pngcairo size 1800,1200 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot layout 3,5
set logscale x 2
set xlabel 'dx (mm)'
set grid lc rgb '#dddddd'
set termoption noenhanced
set key top left font ',8'
set title 'peak_stress (MPa): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 0 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 14 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'peak_strain (1): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 1 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 15 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'ae_before_peak_per_cm2 (1/cm^2): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 2 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 16 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'ae_total_per_cm2 (1/cm^2): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 3 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 17 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'failed_area_share (1): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 4 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 18 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'band_angle (deg): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 5 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 19 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'band_width (mm): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 6 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 20 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'band_width_over_dx (spacings): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 7 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 21 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'ae_energy_per_cm2 (J/m per cm^2): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 8 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 22 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'drop_energy_per_cm2 (J/m per cm^2): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 9 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 23 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'ae_clusters_per_cm2 (1/cm^2): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 10 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 24 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'post_peak_slope (GPa): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 11 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 25 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'b_value (1): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 12 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 26 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
set title 'band_width_over_h (h): seed mean, bars min-max' font ',10'
plot 'convergence_failure.dat' index 13 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 1', \
     'convergence_failure.dat' index 27 using 1:2:3:4 with yerrorlines lw 2 title 'scheme 4'
unset multiplot

unset output
