# Dam break (Martin & Moyce 1952): surge front Z = x_front/a against T = t sqrt(2 g/a), a = 1 m.
# SPH: build/sph2/apps/sph/fsq-sph scenes/sph/dam_break.json --t-end 0.8 --out build/sph2/plots/dam_break
# then: gnuplot -e "series='build/sph2/plots/dam_break/series.csv'" plots/sph_dam_break.gp  (from /work/main)
if (!exists("series")) series = 'build/sph2/plots/dam_break/series.csv'
if (!exists("outfile")) outfile = 'plots/sph_dam_break.png'
data = 'tests/sph/data/martin_moyce_1952.csv'
a = 1.0
g = 9.81
ts = sqrt(2*g/a)
set terminal pngcairo size 900,620 enhanced font 'Sans,13'
set output outfile
set datafile separator ','
set key top left box opaque
set grid
set xlabel 'T = t (2g/a)^{1/2}'
set ylabel 'Z = x_{front} / a'
set xrange [0:3.5]
set yrange [1:5]
set title "Dam break, column a x 2a, a = 1 m, {/Symbol D}x = a/20, (B,C), {/Symbol a} = 0.02, {/Symbol d} = 0.1"
plot series using ($1*ts):($16/a) every ::1 with lines lw 2.5 lc rgb '#1f5fbf' title 'SPH (fsq-sph)', \
     data using ((strcol(1) eq 'front') ? $2 : NaN):3 with points pt 7 ps 1.5 lc rgb '#d62728' title 'Martin and Moyce (1952)', \
     1 + 2*x with lines dt 2 lw 1.5 lc rgb '#555555' title 'shallow water, dZ/dT = 2'
