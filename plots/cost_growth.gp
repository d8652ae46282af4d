# fsq bench: cost growth of sweeps (run in the folder of cost_growth.dat)
reset
do for [fmt in 'png svg'] {
  if (fmt eq 'png') { set terminal pngcairo size 900,650 enhanced font 'DejaVu Sans,12' } else { set terminal svg size 900,650 enhanced font 'DejaVu Sans,12' }
  set output 'cost_growth.'.fmt
  set title 'Sweep time against the number of points (tolerance 1e-13; set-up separate)'
  set logscale xy
  set format x '10^{%L}'
  set format y '10^{%L}'
  set grid
  set xlabel 'points'
  set ylabel 'seconds'
  set key top left
  plot 'cost_growth.dat' index 0 using 1:2 with linespoints lw 2 lc rgb '#1f77b4' title 'figure quantities, 1 thread', \
       'cost_growth.dat' index 1 using 1:2 with linespoints lw 2 dt 2 lc rgb '#1f77b4' title 'figure quantities, 2 threads', \
       'cost_growth.dat' index 2 using 1:2 with linespoints lw 2 lc rgb '#d62728' title 'C and D forms, 1 thread', \
       'cost_growth.dat' index 3 using 1:2 with linespoints lw 2 dt 2 lc rgb '#d62728' title 'C and D forms, 2 threads', \
       'cost_growth.dat' index 2 using 1:3 with lines lw 1 dt 3 lc rgb '#d62728' title 'C/D set-up (oracle + Gamma(x*) table)', \
       'cost_growth.dat' index 0 using 1:3 with lines lw 1 dt 3 lc rgb '#1f77b4' title 'figure set-up (oracle)'
  set output
}
