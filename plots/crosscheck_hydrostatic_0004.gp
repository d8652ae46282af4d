# fsq crosscheck: |smoothing| and |discretisation| error against depth (written by fsq)
set terminal pngcairo size 1400,560 font ',10'
set output 'plots/crosscheck_hydrostatic_0004.png'
set multiplot layout 1,2 title 'fsq crosscheck: out/hydrostatic/snapshot\_0004.csv'
set logscale y
set format y '10^{%L}'
set xlabel 'depth / h'
set key outside right font ',8'
set arrow from 3, graph 0 to 3, graph 1 nohead dt 2
names = 'Gamma gradGamma\_x gradGamma\_y p gradp\_std\_x gradp\_std\_y gradp\_B\_x gradp\_B\_y gradp\_S\_x gradp\_S\_y gradp\_C\_x gradp\_C\_y gradp\_D\_x gradp\_D\_y divu\_B divu\_C divu\_D '
set title 'smoothing error: continuous - exact'
plot for [k=0:16] 'plots/crosscheck_hydrostatic_0004.dat' index k using 1:($2 > 0 ? $2 : 1/0) with points pt 7 ps 0.4 title word(names, k+1)
set title 'discretisation error: particle - continuous'
plot for [k=0:16] 'plots/crosscheck_hydrostatic_0004.dat' index k using 1:($3 > 0 ? $3 : 1/0) with points pt 7 ps 0.4 title word(names, k+1)
unset multiplot
