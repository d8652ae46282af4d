# fsq bench: work-precision plot (run in the folder of work_precision.dat)
reset
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 1800,1000 enhanced font 'DejaVu Sans,12' } else { set terminal svg size 1800,1000 enhanced font 'DejaVu Sans,12' }
  set output 'work_precision.'.fmt
  set multiplot layout 2,3 title 'Time per evaluation against the true error (worst over d/h = 0, 0.5, 1, 2, 2.99; Gaussian b = 3, flat surface; errors < 1e-17 drawn at 1e-17)'
  set logscale xy
  set format x '10^{%L}'
  set format y '10^{%L}'
  set xlabel 'true error'
  set ylabel 'seconds per evaluation'
  set grid
  set xrange [1e-17:10]
  set key top right font ',9'
  set title 'Gamma' noenhanced
  plot 'work_precision.dat' index 0 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 1 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 2 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 3 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 4 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 5 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 6 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 7 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 8 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'gradGamma' noenhanced
  plot 'work_precision.dat' index 9 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 10 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 11 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 12 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 13 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 14 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 15 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 16 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 17 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'gradp_B' noenhanced
  plot 'work_precision.dat' index 18 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 19 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 20 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 21 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 22 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 23 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 24 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 25 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 26 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'gradp_C' noenhanced
  plot 'work_precision.dat' index 27 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 28 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 29 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 30 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 31 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 32 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 33 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 34 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 35 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'divu_full' noenhanced
  plot 'work_precision.dat' index 36 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 37 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 38 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 39 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 40 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 41 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 42 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 43 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 44 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'divu_C' noenhanced
  plot 'work_precision.dat' index 45 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 46 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 47 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 48 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 49 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 50 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 51 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 52 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 53 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  unset multiplot
  set output
}
