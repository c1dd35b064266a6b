# Paper Fig. 9 analogue: direct and cross receptances of the Mévergnies track
# on the Winkler and CLM foundations. Run from the folder holding
# winkler/receptance.csv and clm/receptance.csv (run.sh does).
set terminal pngcairo size 1000,850 noenhanced font ',10'
set output 'figure9-receptance.png'
set datafile separator ','
set multiplot layout 2,1 title 'Mevergnies track receptance (force and displacement on the rail, central sleeper)'
set grid
set key top right
set xrange [0:200]
set ylabel 'receptance [dB re 1 m/N]'
mag(re,im) = 20*log10(sqrt(re**2+im**2))
plot 'winkler/receptance.csv' skip 1 using 1:(mag($2,$3)) w l lw 2 lc rgb '#1f77b4' title 'Winkler, direct', \
     '' skip 1 using 1:(mag($4,$5)) w l lw 2 dt 2 lc rgb '#1f77b4' title 'Winkler, cross', \
     'clm/receptance.csv' skip 1 using 1:(mag($2,$3)) w l lw 2 lc rgb '#d62728' title 'CLM, direct', \
     '' skip 1 using 1:(mag($4,$5)) w l lw 2 dt 2 lc rgb '#d62728' title 'CLM, cross'
set xlabel 'frequency [Hz]'
set ylabel 'phase [deg]'
set yrange [-180:0]
set ytics 30
plot 'winkler/receptance.csv' skip 1 using 1:(180/pi*atan2($3,$2)) w l lw 2 lc rgb '#1f77b4' title 'Winkler, direct', \
     '' skip 1 using 1:(180/pi*atan2($5,$4)) w l lw 2 dt 2 lc rgb '#1f77b4' title 'Winkler, cross', \
     'clm/receptance.csv' skip 1 using 1:(180/pi*atan2($3,$2)) w l lw 2 lc rgb '#d62728' title 'CLM, direct', \
     '' skip 1 using 1:(180/pi*atan2($5,$4)) w l lw 2 dt 2 lc rgb '#d62728' title 'CLM, cross'
unset multiplot
