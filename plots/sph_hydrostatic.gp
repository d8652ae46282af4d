# sph_hydrostatic.gp: hydrostatic tank (fsq-sph, lib/sph/README.md): pressure against depth after
# settling, and the spurious speed over time.
# Data: fsq-sph-validate data --case hydrostatic (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_hydrostatic.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_hydrostatic.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
rho = 1000.0; g = 9.81; H = 1.0
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1800,620 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1800,620 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_hydrostatic.'.fmt
  set multiplot layout 1,3 title "Hydrostatic tank 1 m × 1 m, water at rest, (B,C), α = 0.05, δ = 0.1, 2 s" font ',15'
  set grid lc rgb '#dddddd'
  set title "pressure of every particle at t = 2 s, Δx = H/40"
  set xlabel "depth H − y (m)"
  set ylabel "p (kPa)"
  set xrange [0:1]
  set yrange [0:10]
  unset logscale y
  set key top left box opaque
  plot x*rho*g/1000 with lines lw 1.5 lc rgb '#d62728' title 'ρ g (H − y)', \
       datadir.'/hydrostatic_pressure.csv' using 3:($4/1000) every 37::1 with points pt 6 ps 1.2 lw 1.5 lc rgb '#1f5fbf' title 'SPH particles (every 37th)'
  set title "deviation from ρ g (H − y), every particle, Δx = H/40"
  set ylabel "(p − ρ g (H − y)) / (ρ g H)"
  set yrange [-0.007:0.005]
  set key bottom right box opaque
  plot datadir.'/hydrostatic_pressure.csv' using 3:(($4 - $5)/(rho*g*H)) every ::1 with points pt 7 ps 0.5 lc rgb '#1f5fbf' title 'SPH', \
       0 with lines lw 1.5 lc rgb '#d62728' title 'exact'
  set title "spurious speed (exact: 0)"
  set xlabel "t (s)"
  set ylabel "max |u| / (g H)^{1/2}"
  set xrange [0:2]
  set logscale y
  set format y "10^{%T}"
  set yrange [1e-5:1e-1]
  set key top right box opaque
  plot datadir.'/hydrostatic_series.csv' using 1:2 every ::1 with lines lw 2 lc rgb '#1f5fbf' title 'Δx = H/20', \
       '' using 1:3 every ::1 with lines lw 2 lc rgb '#2ca02c' title 'Δx = H/40'
  unset multiplot
  unset logscale y
  set format y "%g"
}
