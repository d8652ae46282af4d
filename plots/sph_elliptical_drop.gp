# sph_elliptical_drop.gp: Monaghan's elliptical drop (fsq-sph, lib/sph/README.md): semi-axes
# against the ODE dA/dt = A^2 (a^4 - 1)/(a^4 + 1), da/dt = -a A, and their error with resolution.
# Data: fsq-sph-validate data --case drop (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_elliptical_drop.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_elliptical_drop.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
f = datadir.'/elliptical_drop.csv'
# columns: 1 t, 2 a_ode, 3 b_ode, then a, b for h/dx = 1.33 (dx = 0.1, 0.05, 0.025: 4-9) and
# h/dx = 2 (dx = 0.1, 0.05, 0.025: 10-15)
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1400,620 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1400,620 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_elliptical_drop.'.fmt
  set multiplot layout 1,2 title "Elliptical drop (Monaghan 1994): R = 1, A_0 = 100 s^{-1}, c_0 = 1400, (B,C)" font ',15'
  set grid lc rgb '#dddddd'
  set title "semi-axes a (along x) and b (along y), h/Δx = 2, Δx = 0.025"
  set xlabel "t (ms)"
  set ylabel "semi-axis / R"
  set xrange [0:7.6]
  set yrange [0:2.1]
  set key top left box opaque
  plot f using ($1*1000):2 every ::1 with lines lw 2 lc rgb '#d62728' title 'ODE: a', \
       f using ($1*1000):3 every ::1 with lines lw 2 dt 2 lc rgb '#d62728' title 'ODE: b = 1/a', \
       f using ($1*1000):14 every 2::1 with points pt 7 ps 0.9 lc rgb '#1f5fbf' title 'SPH: a', \
       f using ($1*1000):15 every 2::1 with points pt 5 ps 0.9 lc rgb '#1f5fbf' title 'SPH: b'
  set title "error of a against the ODE"
  set ylabel "a_{SPH} / a_{ODE} − 1 (%)"
  set yrange [-3:4.5]
  set key top left box opaque
  plot f using ($1*1000):(100*($4/$2 - 1)) every ::1 with lines lw 1.5 dt 2 lc rgb '#9ecae1' title 'h/Δx = 1.33, Δx = 0.1', \
       f using ($1*1000):(100*($6/$2 - 1)) every ::1 with lines lw 1.5 dt 2 lc rgb '#4292c6' title 'h/Δx = 1.33, Δx = 0.05', \
       f using ($1*1000):(100*($8/$2 - 1)) every ::1 with lines lw 1.5 dt 2 lc rgb '#08306b' title 'h/Δx = 1.33, Δx = 0.025', \
       f using ($1*1000):(100*($10/$2 - 1)) every ::1 with lines lw 2.5 lc rgb '#a1d99b' title 'h/Δx = 2, Δx = 0.1', \
       f using ($1*1000):(100*($12/$2 - 1)) every ::1 with lines lw 2.5 lc rgb '#41ab5d' title 'h/Δx = 2, Δx = 0.05', \
       f using ($1*1000):(100*($14/$2 - 1)) every ::1 with lines lw 2.5 lc rgb '#00441b' title 'h/Δx = 2, Δx = 0.025', \
       0 with lines lw 1 lc rgb '#555555' notitle
  unset multiplot
}
