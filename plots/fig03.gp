# fig03.gp: Colagrossi et al. (2009), Fig. 3.
# Written by `fsq figure 3` from lib/fsq/figures.cpp (edit there, not here).
# Run from plots/: gnuplot fig03.gp   (or gnuplot -e "datadir='...'; outdir='...'" fig03.gp)
reset
if (!exists("datadir")) datadir = 'data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/fig03.csv'
set encoding utf8
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,600 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,600 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/fig03.'.fmt
  set multiplot layout 1,2 title "Fig. 3: Γ(x) and its gradient against the distance from a flat free surface (h = 1)" font ',15'
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "Γ = ∫_{Ω*} W dV*"
  set xlabel "|y| / h"
  set ylabel "Γ"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 0 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "Gaussian (B1), b = 3, h = 1", \
       data index 1 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "Wendland C2, h = 1", \
       data index 2 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "cubic B-spline, h = 1"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "∂Γ/∂y = ∫_{Ω*} ∂W/∂y dV*"
  set xlabel "|y| / h"
  set ylabel "∂Γ/∂y  (× h)"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 3 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "Gaussian (B1), b = 3, h = 1", \
       data index 4 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "Wendland C2, h = 1", \
       data index 5 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "cubic B-spline, h = 1"
  unset multiplot
  set output
}
