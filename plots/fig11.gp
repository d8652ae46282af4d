# fig11.gp: Colagrossi et al. (2009), Fig. 11.
# Written by `fsq figure 11` from lib/fsq/paper/figures.cpp (edit there, not here).
# Run from plots/: gnuplot fig11.gp   (or gnuplot -e "datadir='...'; outdir='...'" fig11.gp)
reset
if (!exists("datadir")) datadir = 'data'
if (!exists("outdir")) outdir = '.'
data = datadir.'/fig11.csv'
set encoding utf8
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1500,600 enhanced font 'DejaVu Sans,14' } else { set terminal svg size 1500,600 enhanced font 'DejaVu Sans,14' }
  set output outdir.'/fig11.'.fmt
  set multiplot layout 1,2 title "Fig. 11: u = (x^2+xy+y^2, x^2-2xy+y^2), h = 0.05: full and B divergences are both close to div u = 3y" font ',15'
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "u = (x^2+xy+y^2, x^2-2xy+y^2), h = 0.05"
  set xlabel "|y|"
  set ylabel "div {/:Bold u}"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [0:0.15000000000000002]
  set offsets 0, 0, graph 0.05, graph 0.05
  set key top right Left reverse box opaque spacing 1.3 width 1
  plot data index 0 skip 1 using 1:2 with lines lc rgb '#505050' lw 5 dt solid title "analytic", \
       data index 1 skip 1 using 1:2 with lines lc rgb '#d62728' lw 2.5 dt (12,6) title "⟨div {/:Bold u}⟩, h = 0.05", \
       data index 2 skip 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 dt (12,5,2,5) title "⟨div {/:Bold u}⟩^B, h = 0.05"
  unset object; unset arrow; unset label; unset key; set size noratio
  set datafile separator ','
  set title "u near the free surface y = 0"
  set xlabel "x"
  set ylabel "y"
  set grid lc rgb '#dddddd'
  set border lw 1.2
  set autoscale y
  set xrange [-0.16200000000000003:0.16200000000000003]
  set yrange [-0.18750000000000003:0.037500000000000006]
  set size ratio -1
  set offsets 0, 0, 0, 0
  set object 1 rect from -0.16200000000000003,-0.18750000000000003 to 0.16200000000000003,0 fc rgb '#dbe9f6' fs solid 1.0 noborder behind
  set arrow 1 from -0.16200000000000003,0 to 0.16200000000000003,0 nohead lw 2.5 lc rgb '#1f4e79' front
  set label 1 'free surface y = 0' at -0.15000000000000002,0.016875000000000005 tc rgb '#1f4e79' front
  set label 2 'fluid' at 0.10500000000000001,-0.17250000000000001 tc rgb '#1f4e79' front
  plot data index 3 skip 1 using ($1-$5/2):($2-$6/2):5:6 with vectors head filled size screen 0.008,25 lw 1.6 lc rgb '#c0392b' notitle
  unset multiplot
  set output
}
