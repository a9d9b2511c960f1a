# gate_operating_characteristic: the gate section of rocksph's report (verification/report/gate_report.cpp).
# Re-run: gnuplot gate_operating_characteristic.gp
if (!exists('out')) out = 'gate_operating_characteristic.png'
set terminal pngcairo size 1000,600 enhanced font 'Sans,11'
set encoding utf8
set output out
set title 'Operating characteristic of rocksph gate: rate of "changed" against the size of the change'
set xlabel 'relative change of the parameter (%)'
set ylabel 'rate of "changed"'
set termoption noenhanced
set yrange [-0.05:1.05]
set logscale x
set grid lc rgb '#dddddd'
set key bottom right box opaque
plot 'gate_oc.dat' index 0 using 1:2:3:4 with yerrorbars pt 7 ps 1.5 title 'material.phi1_deg = 6, 16 seeds', \
     'gate_oc.dat' index 1 using 1:2:3:4 with yerrorbars pt 6 ps 1.5 title 'material.phi1_deg = 6, 8 seeds', \
     'gate_oc.dat' index 2 using 1:2:3:4 with yerrorbars pt 7 ps 1.5 title 'material.phi1_deg = 5.5, 16 seeds', \
     'gate_oc.dat' index 3 using 1:2:3:4 with yerrorbars pt 6 ps 1.5 title 'material.phi1_deg = 5.5, 8 seeds', \
     'gate_oc.dat' index 4 using 1:2:3:4 with yerrorbars pt 7 ps 1.5 title 'material.k2 = 0.6, 16 seeds', \
     'gate_oc.dat' index 5 using 1:2:3:4 with yerrorbars pt 6 ps 1.5 title 'material.k2 = 0.6, 8 seeds', \
     'gate_oc.dat' index 6 using 1:2:3:4 with yerrorbars pt 7 ps 1.5 title 'material.k2 = 0.55, 16 seeds', \
     'gate_oc.dat' index 7 using 1:2:3:4 with yerrorbars pt 6 ps 1.5 title 'material.k2 = 0.55, 8 seeds', \
     'gate_oc.dat' index 8 using 1:2:3:4 with yerrorbars pt 7 ps 1.5 title 'heterogeneity.weibull_x0 = 3.33e+07, 16 seeds', \
     'gate_oc.dat' index 9 using 1:2:3:4 with yerrorbars pt 6 ps 1.5 title 'heterogeneity.weibull_x0 = 3.33e+07, 8 seeds'

unset output
