# fig07.gp: Colagrossi et al. (2009), Fig. 7.
# Written by `fsq figure 7` from lib/fsq/paper/figures.cpp (edit there, not here).
# Run from plots/: gnuplot fig07.gp   (or gnuplot -e "datadir='...'; outdir='...'" fig07.gp)
reset
if (!exists("datadir")) datadir = 'data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/fig07.csv'
set encoding utf8
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,600 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,600 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/fig07.'.fmt
  set multiplot layout 1,2 title "Fig. 7: p = -y(1 + x + y), h = 0.05: Shepard is best in y, worse than the standard formula in x" font ',15'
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
       data index 1 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "⟨∇p⟩, h = 0.05", \
       data index 2 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (12,5,2,5) title "⟨∇p⟩^B, h = 0.05", \
       data index 3 skip 1 using 1:2 with lines lc rgb '#2ca02c' lw 2.5 dt (2,4) title "⟨∇p⟩^S, h = 0.05"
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
  plot data index 4 skip 1 using 1:2 with lines lc rgb '#505050' lw 5 dt solid title "analytic", \
       data index 5 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "⟨∇p⟩, h = 0.05", \
       data index 6 skip 1 using 1:2 with lines lc rgb '#2ca02c' lw 2.5 dt (2,4) title "⟨∇p⟩^S, h = 0.05"
  unset multiplot
  set output
}
