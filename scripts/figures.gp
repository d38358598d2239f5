# The figures of make reproduce, from the runs' CSVs (scripts/reproduce.sh calls this after the
# runs): gnuplot -e "out='out'" scripts/figures.gp
#   out/figures/crack_tip_vs_time.png  the three plates' crack tip and crack speed against time
#   out/figures/load_displacement.png  the bare, top- and bottom-retrofitted beams' load against displacement
if (!exists("out")) out = 'out'
set datafile separator comma
set terminal pngcairo size 1200,900 noenhanced font ',12'
set grid
set key top left box opaque

plates = "notched_plate_ductile notched_plate_intermediate notched_plate_brittle"
plate_titles = "'ductile LJ (3,5)' 'intermediate LJ (5,10)' 'brittle LJ (7,14)'"
colors = "#1f77b4 #ff7f0e #d62728"

set output out.'/figures/crack_tip_vs_time.png'
set multiplot layout 2,1 title "Notched plates: the main crack's tip (each scene's crack.join)"
set ylabel 'tip x (cm)'
set xlabel 'time (ms)'
plot for [i=1:3] out.'/'.word(plates,i).'/crack_tip.csv' using 'time_ms':'tip_x_cm' \
     with lines lw 2 lc rgb word(colors,i) title word(plate_titles,i)
set ylabel 'tip speed (m/s)'
plot for [i=1:3] out.'/'.word(plates,i).'/crack_tip.csv' using 'time_ms':'speed_m_per_s' \
     with lines lw 1.5 lc rgb word(colors,i) title word(plate_titles,i)
unset multiplot

beams = "beam_bare beam_retrofit_top beam_retrofit_bottom"
beam_titles = "'bare' 'retrofit on top' 'retrofit at the bottom'"
set terminal pngcairo size 1200,750 noenhanced font ',12'
set output out.'/figures/load_displacement.png'
set title 'Beams under a mid-span load at 50 cm/s: load against load-point displacement'
set xlabel 'load-point displacement (cm)'
set ylabel 'load (N)'
plot for [i=1:3] out.'/'.word(beams,i).'/load_displacement.csv' using 'load_displacement_cm':'load_N' \
     with lines lw 1.5 lc rgb word(colors,i) title word(beam_titles,i)
unset output
