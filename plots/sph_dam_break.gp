# sph_dam_break.gp: dam break (Martin & Moyce 1952), fsq-sph (lib/sph/README.md): surge front
# Z = x_front / a against T = t (2 g / a)^{1/2}, a = 1 m, Δx = a/20.
# Data: fsq-sph-validate data --case dam_break (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_dam_break.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_dam_break.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
mm = '../tests/sph/data/martin_moyce_1952.csv'
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1000,650 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1000,650 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_dam_break.'.fmt
  set title "Dam break, column a × 2a, a = 1 m, Δx = a/20, (B,C), α = 0.02, δ = 0.1"
  set key top left box opaque
  set grid lc rgb '#dddddd'
  set xlabel 'T = t (2g/a)^{1/2}'
  set ylabel 'Z = x_{front} / a'
  set xrange [0:3.5]
  set yrange [1:5]
  plot datadir.'/dam_break.csv' using 2:3 every ::1 with lines lw 2.5 lc rgb '#1f5fbf' title 'SPH (fsq-sph)', \
       mm using ((strcol(1) eq 'front') ? $2 : NaN):3 with points pt 7 ps 1.5 lc rgb '#d62728' title 'Martin and Moyce (1952)', \
       1 + 2*x with lines dt 2 lw 1.5 lc rgb '#555555' title 'shallow water, dZ/dT = 2'
}
