# sph_forced_sway.gp: forced sway x_T = X sin(omega t) of a 1 m × 0.5 m tank (fsq-sph,
# lib/sph/README.md) against the linear steady state (lib/sph/fsq/sph/linear_sloshing.hpp: eq. 4
# for the surface, eq. 6 for the wall force); X = 5 mm, Δx = H/20, (B,C).
# Data: fsq-sph-validate data --case forced_sway (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_forced_sway.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_forced_sway.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
# forced_sway_R.csv: 1 t, 2-3 mode 1 (SPH, linear), 4-5 mode 3, 6-7 wall elevation, 8-9 force
# forced_sway_points.csv: 1 ratio, 2 dx, 3-4 mode 1, 5-6 mode 3, 7-8 wall, 9-10 force
# forced_sway_response.csv: 1 ratio, 2 Ahat_1 / X, 3 eta(0) / X, 4 F / (rho L H X omega_1^2)
X = 0.005
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,1000 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,1000 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_forced_sway.'.fmt
  set multiplot layout 2,2 title "Forced sway of a 1 m × 0.5 m tank, X = 5 mm, Δx = H/20, (B,C), started on the linear steady state: SPH (solid) against linear theory (dashed)" font ',15'
  set grid lc rgb '#dddddd'
  set xlabel "t (s)"
  set key top center box opaque horizontal maxrows 2
  do for [r in "0.7 1.3"] {
    f = datadir.'/forced_sway_'.r.'.csv'
    set title sprintf("ω = %s ω_1: surface mode-1 amplitude and wall elevation", r)
    set ylabel "elevation (mm)"
    set autoscale x
    if (r eq "0.7") { set yrange [-9:12] } else { set yrange [-18:27] }
    plot f using 1:($2*1000) every ::1 with lines lw 2.5 lc rgb '#1f5fbf' title 'mode 1, SPH', \
         f using 1:($3*1000) every ::1 with lines lw 2 dt 2 lc rgb '#d62728' title 'mode 1, linear Â_1 sin ωt', \
         f using 1:($6*1000) every ::1 with lines lw 1.5 lc rgb '#2ca02c' title 'wall, SPH', \
         f using 1:($7*1000) every ::1 with lines lw 1.5 dt 2 lc rgb '#ff7f0e' title 'wall, linear η(0, t)'
  }
  set title "horizontal force of the fluid on the walls"
  set ylabel "F_x (N per m of span)"
  set yrange [-80:80]
  set xrange [0:7]
  f7 = datadir.'/forced_sway_0.7.csv'; f13 = datadir.'/forced_sway_1.3.csv'
  plot f7 using 1:8 every ::1 with lines lw 2 lc rgb '#1f5fbf' title 'SPH, 0.7 ω_1', \
       f7 using 1:9 every ::1 with lines lw 2 dt 2 lc rgb '#d62728' title 'linear, 0.7 ω_1', \
       f13 using 1:8 every ::1 with lines lw 2 lc rgb '#2ca02c' title 'SPH, 1.3 ω_1', \
       f13 using 1:9 every ::1 with lines lw 2 dt 2 lc rgb '#ff7f0e' title 'linear, 1.3 ω_1'
  set title "steady response amplitude (coefficient of sin ωt) / X"
  set xlabel "ω / ω_1"
  set ylabel "amplitude / X"
  set xrange [0:2.2]
  set yrange [-8:8]
  set key top left box opaque vertical maxrows 4 maxcols 1 width -4
  set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 3 lc rgb '#555555'
  set label 1 'ω_1' at 1.02, graph 0.05 tc rgb '#555555'
  set arrow 2 from 1.808, graph 0 to 1.808, graph 1 nohead dt 3 lc rgb '#555555'
  set label 2 'ω_3' at 1.828, graph 0.05 tc rgb '#555555'
  pts = datadir.'/forced_sway_points.csv'
  plot datadir.'/forced_sway_response.csv' using 1:2 every ::1 with lines lw 2 lc rgb '#d62728' title 'linear Â_1 / X', \
       '' using 1:3 every ::1 with lines lw 2 dt 2 lc rgb '#ff7f0e' title 'linear η(0) / X', \
       pts using 1:($3/X) every ::1 with points pt 7 ps 1.8 lc rgb '#1f5fbf' title 'SPH mode 1', \
       pts using 1:($7/X) every ::1 with points pt 4 ps 1.8 lw 2 lc rgb '#2ca02c' title 'SPH wall'
  unset arrow; unset label
  unset multiplot
}
