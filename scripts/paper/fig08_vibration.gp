# The paper's Fig. 8: porosity against time on the vibration table (0.64 mm, 60 Hz, 14 kPa).
load 'scripts/paper/common.gp'
set title "Fig. 8: vibration table, 0.64 mm, 60 Hz, 14 kPa: core porosity (drpack: reduced and full box)"
set xlabel 'time (s)'
set ylabel 'porosity'
set xrange [0:26]
set yrange [0.335:0.42]
set key top right
set label 1 at p_vibration_time_s, p_vibration_porosity point pt 6 ps 2 lc rgb '#aa0000'
full = have('densest_full_windows.dat') ? sprintf("'%s/densest_full_windows.dat' using (($1+$2)/2):3:4 with yerrorbars pt 5 lc 4 title 'drpack, full box: half-second means +- core error', d_full_qvc0 with lines dt 4 lw 2 lc 4 title 'drpack, full box: QVC mu_c = 0, same loose state',", data) : ""
eval "plot ".full." data.'/densest_reduced_cycles.dat' using 2:3 with lines lc 1 title 'drpack, reduced box: cycle means', data.'/densest_reduced_windows.dat' using (($1+$2)/2):3:4 with yerrorbars pt 7 lc 2 title 'drpack, reduced box: half-second means +- core error', d_reduced_qvc0 with lines dt 3 lw 2 lc 3 title 'drpack, reduced box: QVC mu_c = 0, same loose state', p_vibration_porosity with lines dt 2 lw 2 lc rgb '#aa0000' title 'paper: 0.340 (its sphere), steady after about 25 s', NaN with points pt 6 ps 2 lc rgb '#aa0000' notitle"
