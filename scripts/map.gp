# The ductility map from scripts/map.py's tables: gnuplot -e "dir='out/map'" scripts/map.gp
if (!exists("dir")) dir = 'out/map'
set terminal pngcairo size 1400,1000 noenhanced font ',11'
set output dir.'/ductility_map.png'
set multiplot layout 2,2 title 'LJ (p, 2p), p = 3..7 (necking strain falls with p); lines: no scatter, points: Weibull m = 20 scatter, mean and sd over 3 seeds'
set grid
set xlabel 'necking strain rd/r0 - 1'
set key top right box opaque
rates = '40 80 160'
f(kind, r) = sprintf('%s/map_%s_%s.dat', dir, kind, r)
do for [panel in '3 9 6 15'] {
  c = int(panel)
  if (c == 3) { set key top left box opaque } else { set key top right box opaque }
  set ylabel (c == 3 ? 'crack initiation time (ms)' : c == 9 ? 'mean tip speed / Rayleigh speed' : c == 6 ? 'mean tip speed (m/s)' : 'max microcracks')
  plot for [i=1:3] f('plain', word(rates, i)) using 1:c with linespoints lc i lw 2 title word(rates, i).' cm/s', \
       for [i=1:3] f('scatter', word(rates, i)) using 1:c:(column(c+1)) with yerrorbars lc i pt 7 notitle
}
unset multiplot
set output dir.'/ductility_roughness.png'
set terminal pngcairo size 800,560 noenhanced font ',11'
set ylabel 'roughness (cm)'
set title 'Roughness of the main crack'
plot for [i=1:3] f('plain', word(rates, i)) using 1:12 with linespoints lc i lw 2 title word(rates, i).' cm/s', \
     for [i=1:3] f('scatter', word(rates, i)) using 1:12:13 with yerrorbars lc i pt 7 notitle
