# sph_standing_wave.gp: first standing-wave mode of a 1 m × 0.5 m tank (fsq-sph,
# lib/sph/README.md): the wall elevation against the linear mode eta = a sin(omega_1 t),
# omega_1^2 = g k_1 tanh(k_1 H), k_1 = pi / L.
# Data: fsq-sph-validate data --case standing_wave (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_standing_wave.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_standing_wave.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
L = 1.0; H = 0.5; g = 9.81; a = 0.01
k1 = pi/L
w1 = sqrt(g*k1*tanh(k1*H))
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1200,600 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1200,600 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_standing_wave.'.fmt
  set title sprintf("Standing wave, mode 1 of a 1 m × 0.5 m tank, amplitude 1 cm, (B,C), α = 0.01, δ = 0.1\nlinear theory: η = a sin(ω_1 t), ω_1 = %.4f rad/s, T_1 = %.4f s (undamped)", w1, 2*pi/w1)
  set grid lc rgb '#dddddd'
  set xlabel "t (s)"
  set ylabel "η at the left wall (cm)"
  set xrange [0:3]
  set yrange [-1.5:1.5]
  set key bottom left box opaque horizontal
  set samples 1000
  plot datadir.'/standing_wave.csv' using 1:($2*100) every ::1 with lines lw 2.5 lc rgb '#9ecae1' title 'SPH Δx = H/10', \
       '' using 1:($3*100) every ::1 with lines lw 3 lc rgb '#1f5fbf' title 'SPH Δx = H/20', \
       a*100*sin(w1*x) with lines lw 2 dt (8,6) lc rgb '#d62728' title 'linear theory'
}
