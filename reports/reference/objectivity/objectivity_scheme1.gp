# the objectivity section of rocksph's report (verification/report/objectivity_report.cpp).
# Re-run: gnuplot objectivity_scheme1.gp
if (!exists('out')) out = 'objectivity_scheme1.png'
set terminal pngcairo size 2000,850 enhanced font 'Sans,11'
set encoding utf8
set output out
set multiplot layout 2,5
set logscale x 2
set xlabel 'dx (mm)'
set grid lc rgb '#dddddd'
set termoption noenhanced
set key top left font ',7'
set title 'peak_stress (MPa)' font ',10'
plot 'objectivity_scheme1.dat' index 0 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 10 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 20 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 30 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 40 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 50 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'peak_strain (1)' font ',10'
plot 'objectivity_scheme1.dat' index 1 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 11 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 21 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 31 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 41 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 51 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'post_peak_slope (GPa)' font ',10'
plot 'objectivity_scheme1.dat' index 2 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 12 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 22 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 32 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 42 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 52 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'drop_energy_per_cm2 (J/m per cm^2)' font ',10'
plot 'objectivity_scheme1.dat' index 3 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 13 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 23 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 33 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 43 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 53 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'ae_energy_per_cm2 (J/m per cm^2)' font ',10'
plot 'objectivity_scheme1.dat' index 4 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 14 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 24 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 34 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 44 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 54 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'ae_clusters_per_cm2 (1/cm^2)' font ',10'
plot 'objectivity_scheme1.dat' index 5 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 15 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 25 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 35 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 45 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 55 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'b_value (1)' font ',10'
plot 'objectivity_scheme1.dat' index 6 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 16 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 26 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 36 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 46 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 56 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'band_width (mm)' font ',10'
plot 'objectivity_scheme1.dat' index 7 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 17 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 27 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 37 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 47 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 57 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'band_width_over_h (h)' font ',10'
plot 'objectivity_scheme1.dat' index 8 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 18 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 28 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 38 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 48 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 58 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
set title 'ae_total_per_cm2 (1/cm^2)' font ',10'
plot 'objectivity_scheme1.dat' index 9 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h/dx', \
     'objectivity_scheme1.dat' index 19 using 1:2:3:4 with yerrorlines lw 2 title 'shu2020, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 29 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h/dx', \
     'objectivity_scheme1.dat' index 39 using 1:2:3:4 with yerrorlines lw 2 title 'crack_band, fixed h 2.4 mm', \
     'objectivity_scheme1.dat' index 49 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h/dx', \
     'objectivity_scheme1.dat' index 59 using 1:2:3:4 with yerrorlines lw 2 title 'nonlocal_onset, fixed h 2.4 mm'
unset multiplot

unset output
