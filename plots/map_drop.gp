# map_drop.gp, written by `fsq maps` from lib/fsq/paper/maps.cpp (edit there).
# Run from its folder: gnuplot map_drop.gp   (or gnuplot -e "datadir='...'; outdir='...'" map_drop.gp)
if (!exists("datadir")) datadir = '../reference_data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/map_drop.csv'
set encoding utf8
set datafile separator ','
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1400,640 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1400,640 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/map_drop.'.fmt
  set multiplot layout 1,2 title "Drop of radius R = 2δ: Γ below 1/2 on its convex surface, |∇Γ| over the whole layer" font ',15'
  set size ratio -1
  set xrange [-6.6000000000000005:6.6000000000000005]
  set yrange [-6.6000000000000005:6.6000000000000005]
  set xlabel 'x / h'
  set ylabel 'y / h'
  set tics out
  set object 1 circle at 0,0 size 6 fs empty border lc rgb '#1f4e79' lw 2.5 front
  set title 'Γ (Gaussian, b = 3)'
  set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')
  set cbrange [0:1]
  plot data skip 5 using 1:2:3 with image notitle
  set title '|∇Γ| h'
  set palette defined (0 '#ffffff', 1 '#fdae61', 2 '#7b3294')
  set autoscale cb
  plot data skip 5 using 1:2:4 with image notitle
  unset multiplot
  set output
}
