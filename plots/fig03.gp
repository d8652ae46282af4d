# fig03.gp: Colagrossi et al. (2009), Fig. 3.
# Written by `fsq figure 3` from lib/fsq/paper/figures.cpp (edit there, not here).
# Run from plots/: gnuplot fig03.gp   (or gnuplot -e "datadir='...'; outdir='...'" fig03.gp)
reset
if (!exists("datadir")) datadir = 'data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/fig03.csv'
set encoding utf8
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,1120 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,1120 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/fig03.'.fmt
  set multiplot layout 2,2 title "Fig. 3: Γ(x) near a flat, a curved and a cornered free surface (h = 1; lower row: Gaussian (B1), b = 3, h = 1)" font ',15'
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "Γ = ∫_{Ω*} W dV*, flat surface y = 0"
  set xlabel "|y| / h"
  set ylabel "Γ"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set ytics autofreq
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 0 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "Gaussian (B1), b = 3, h = 1", \
       data index 1 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "Wendland C2, h = 1", \
       data index 2 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "cubic B-spline, h = 1"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "∂Γ/∂y = ∫_{Ω*} ∂W/∂y dV*, flat surface y = 0"
  set xlabel "|y| / h"
  set ylabel "∂Γ/∂y  (× h)"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set ytics autofreq
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 3 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "Gaussian (B1), b = 3, h = 1", \
       data index 4 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "Wendland C2, h = 1", \
       data index 5 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "cubic B-spline, h = 1"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "Γ inside a drop, outside a cavity (normal to the circle), R = 2δ = 6h"
  set xlabel "distance d from the surface / h"
  set ylabel "Γ"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set ytics autofreq
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 6 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "flat y = 0", \
       data index 7 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "drop, Γ(0) ≈ 1/2 − 0.141 h/R", \
       data index 8 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "cavity, Γ(0) ≈ 1/2 + 0.141 h/R"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "Γ along the bisector of a corner"
  set xlabel "distance s from the vertex / h"
  set ylabel "Γ"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set ytics 0.25
  set xrange [0:3]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key bottom right Left reverse box opaque spacing 1.3 width 1
  plot data index 9 skip 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2.5 dt solid title "flat y = 0", \
       data index 10 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "90° corner, Γ(vertex) = 1/4", \
       data index 11 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (2,4) title "270° corner, Γ(vertex) = 3/4"
  unset multiplot
  set output
}
