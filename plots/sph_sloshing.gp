# sph_sloshing.gp: free sloshing after a burst (scenes/sph/sloshing_burst.json), fsq-sph
# (lib/sph/README.md): the wall elevation against t with a sine at the linear-theory frequency
# omega_1^2 = g k_1 tanh(k_1 H), k_1 = pi/L, fitted in amplitude, phase and mean over the free
# phase only (its frequency is not fitted).
# Data: fsq-sph-validate data --case sloshing_burst (scenes/sph/plots.sh). Run from plots/:
#   gnuplot sph_sloshing.gp   (or gnuplot -e "datadir='...'; outdir='...'" sph_sloshing.gp)
if (!exists("datadir")) datadir = '../reference_data/sph'
if (!exists("outdir")) outdir = '.'
series = datadir.'/sloshing_burst.csv'
L = 1.0; H = 0.5; g = 9.81
k1 = pi/L
w1 = sqrt(g*k1*tanh(k1*H))
T1 = 2*pi/w1
tsway = T1
set encoding utf8
set datafile separator ','
set fit quiet
set fit logfile '/dev/null'
c = 0.5; A = 0.01; B = 0.01
f(t) = c + A*cos(w1*t) + B*sin(w1*t)
fit [tsway+0.02:*] f(x) series using 1:2 every ::1 via c, A, B
phase = atan2(B, A)/w1
t0 = phase; while (t0 < tsway) { t0 = t0 + T1 }
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1100,620 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1100,620 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/sph_sloshing.'.fmt
  set key bottom right box opaque
  set grid lc rgb '#dddddd'
  set xlabel 't (s)'
  set ylabel 'η at the left wall (m)'
  set yrange [0.46:0.53]
  set title sprintf("Sloshing, 1 m × 0.5 m tank, swayed 5 mm at ω_1 for one period, then free; Δx = H/20, (B,C)\nlinear theory T_1 = 2π/ω_1 = %.4f s; red ticks at the top: crests every T_1 after the sway", T1)
  unset arrow; unset label
  set arrow from tsway, graph 0 to tsway, graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'
  set label 'sway stops' at tsway, graph 0.94 offset 0.6,0 tc rgb '#555555'
  do for [n=0:20] { tn = t0 + n*T1; if (tn < 6.0) { set arrow from tn, graph 0.9 to tn, graph 1 nohead lw 2 lc rgb '#d62728' } }
  plot series using 1:2 every ::1 with lines lw 2.5 lc rgb '#1f5fbf' title 'SPH (fsq-sph), wall elevation', \
       [tsway:*] f(x) with lines dt 2 lw 2 lc rgb '#d62728' title sprintf('linear theory, ω_1 = %.4f rad/s (A, phase, mean fitted)', w1)
}
