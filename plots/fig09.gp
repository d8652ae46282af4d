# fig09.gp: Colagrossi et al. (2009), Fig. 9.
# Written by `fsq figure 9` from lib/fsq/paper/figures.cpp (edit there, not here).
# Run from plots/: gnuplot fig09.gp   (or gnuplot -e "datadir='...'; outdir='...'" fig09.gp)
reset
if (!exists("datadir")) datadir = 'data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/fig09.csv'
set encoding utf8
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,600 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,600 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/fig09.'.fmt
  set multiplot layout 1,2 title "Fig. 9: quadratic p = -y(1 + x + y), h = 0.05: C against B, y and x derivatives" font ',15'
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "p = -y(1 + x + y), h = 0.05, y derivative"
  set xlabel "|y|"
  set ylabel "∂p/∂y"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [0:0.15000000000000002]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key top right Left reverse box opaque spacing 1.3 width 1
  plot data index 0 skip 1 using 1:2 with lines lc rgb '#505050' lw 5 dt solid title "analytic", \
       data index 1 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (12,5,2,5) title "⟨∇p⟩^B, h = 0.05", \
       data index 2 skip 1 using 1:2 with lines lc rgb '#9467bd' lw 2.5 dt (24,7) title "⟨∇p⟩^C, h = 0.05"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "p = -y(1 + x + y), h = 0.05, x derivative"
  set xlabel "|y|"
  set ylabel "∂p/∂x"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [0:0.15000000000000002]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key top left Left reverse box opaque spacing 1.3 width 1
  plot data index 3 skip 1 using 1:2 with lines lc rgb '#505050' lw 5 dt solid title "analytic", \
       data index 4 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (12,5,2,5) title "⟨∇p⟩^B, h = 0.05", \
       data index 5 skip 1 using 1:2 with lines lc rgb '#9467bd' lw 2.5 dt (24,7) title "⟨∇p⟩^C, h = 0.05"
  unset multiplot
  set output
}
