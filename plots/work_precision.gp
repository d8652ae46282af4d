# fsq bench: work-precision plot (run in the folder of work_precision.dat); rows: geometries, columns: quantities
reset
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 2700,1500 enhanced font 'DejaVu Sans,12' } else { set terminal svg size 2700,1500 enhanced font 'DejaVu Sans,12' }
  set output 'work_precision.'.fmt
  set multiplot layout 3,6 title 'Time per evaluation against the true error (worst over d/h = 0, 0.5, 1, 2, 2.99; Gaussian b = 3; rows: flat h = 1, drop and wave h = 0.1; errors < 1e-17 drawn at 1e-17)'
  set logscale xy
  set format x '10^{%L}'
  set format y '10^{%L}'
  set xlabel 'true error'
  set ylabel 'seconds per evaluation'
  set grid
  set xrange [1e-17:10]
  set yrange [1e-7:100]
  set key top right font ',8'
  set title 'flat: Gamma' noenhanced
  plot 'work_precision.dat' index 0 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 1 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 2 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 3 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 4 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 5 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 6 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 7 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 8 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'flat: gradGamma' noenhanced
  plot 'work_precision.dat' index 9 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 10 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 11 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 12 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 13 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 14 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 15 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 16 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 17 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'flat: gradp_B' noenhanced
  plot 'work_precision.dat' index 18 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 19 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 20 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 21 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 22 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 23 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 24 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 25 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 26 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'flat: gradp_C' noenhanced
  plot 'work_precision.dat' index 27 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 28 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 29 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 30 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 31 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 32 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 33 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 34 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 35 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'flat: divu_full' noenhanced
  plot 'work_precision.dat' index 36 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 37 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 38 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 39 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 40 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 41 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 42 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 43 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 44 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'flat: divu_C' noenhanced
  plot 'work_precision.dat' index 45 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 46 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 47 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 48 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 49 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 50 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 51 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 52 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 53 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: Gamma' noenhanced
  plot 'work_precision.dat' index 54 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 55 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 56 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 57 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 58 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 59 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 60 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 61 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 62 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: gradGamma' noenhanced
  plot 'work_precision.dat' index 63 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 64 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 65 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 66 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 67 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 68 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 69 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 70 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 71 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: gradp_B' noenhanced
  plot 'work_precision.dat' index 72 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 73 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 74 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 75 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 76 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 77 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 78 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 79 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 80 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: gradp_C' noenhanced
  plot 'work_precision.dat' index 81 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 82 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 83 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 84 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 85 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 86 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 87 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 88 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 89 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: divu_full' noenhanced
  plot 'work_precision.dat' index 90 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 91 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 92 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 93 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 94 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 95 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 96 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 97 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 98 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'drop: divu_C' noenhanced
  plot 'work_precision.dat' index 99 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 100 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 101 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 102 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 103 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 104 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 105 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 106 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 107 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: Gamma' noenhanced
  plot 'work_precision.dat' index 108 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 109 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 110 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 111 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 112 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 113 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 114 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 115 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 116 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: gradGamma' noenhanced
  plot 'work_precision.dat' index 117 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 118 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 119 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 120 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 121 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 122 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 123 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 124 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 125 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: gradp_B' noenhanced
  plot 'work_precision.dat' index 126 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 127 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 128 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 129 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 130 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 131 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 132 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 133 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 134 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: gradp_C' noenhanced
  plot 'work_precision.dat' index 135 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 136 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 137 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 138 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 139 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 140 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 141 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 142 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 143 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: divu_full' noenhanced
  plot 'work_precision.dat' index 144 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 145 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 146 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 147 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 148 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 149 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 150 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 151 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 152 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  set title 'wave: divu_C' noenhanced
  plot 'work_precision.dat' index 153 using 1:2 with linespoints lw 2 pt 1 lc rgb '#000000' title 'fsq' noenhanced, \
       'work_precision.dat' index 154 using 1:2 with linespoints lw 2 pt 2 lc rgb '#1f77b4' title 'hcubature_box' noenhanced, \
       'work_precision.dat' index 155 using 1:2 with linespoints lw 2 pt 3 lc rgb '#2ca02c' title 'hcubature_split' noenhanced, \
       'work_precision.dat' index 156 using 1:2 with linespoints lw 2 pt 4 lc rgb '#17becf' title 'hcubature_split_nested' noenhanced, \
       'work_precision.dat' index 157 using 1:2 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'gsl_cquad' noenhanced, \
       'work_precision.dat' index 158 using 1:2 with linespoints lw 2 pt 6 lc rgb '#d62728' title 'boost_gauss_kronrod' noenhanced, \
       'work_precision.dat' index 159 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'boost_tanh_sinh' noenhanced, \
       'work_precision.dat' index 160 using 1:2 with linespoints lw 2 pt 8 lc rgb '#8c564b' title 'gsl_vegas' noenhanced, \
       'work_precision.dat' index 161 using 1:2 with linespoints lw 2 pt 9 lc rgb '#e377c2' title 'particle_lattice' noenhanced
  unset multiplot
  set output
}
