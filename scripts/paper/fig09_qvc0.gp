# The paper's Fig. 9: porosity against time in QVC with mu_c = 0 under 14 kPa.
load 'scripts/paper/common.gp'
set title "Fig. 9: QVC, mu_c = 0, platen at 14 kPa: core porosity"
set xlabel 'time (s)'
set ylabel 'porosity'
set xrange [0:2.2]
set yrange [0.33:0.42]
set key top right
set label 1 at p_qvc0_time_s, p_qvc0_porosity point pt 6 ps 2 lc rgb '#aa0000'
full = have('densest_full_qvc.dat') ? sprintf("'%s/densest_full_qvc.dat' using 1:2 with lines lw 2 lc 4 title 'drpack, full box, densest run',", data) : ""
eval "plot ".full." data.'/densest_reduced_qvc.dat' using 1:2 with lines lw 2 lc 1 title 'drpack, reduced box 5 x 5 x 15 cm', data.'/u153_full_mu0_run_on.dat' using 1:2 with lines lw 2 lc 2 title 'drpack, full box: run on past its stop (physics 4)', '+' using (d_dense_simulated_s):(d_dense_core_porosity):(d_dense_core_se) every ::0::0 with yerrorbars pt 7 ps 1.5 lc 3 title 'drpack, full box: end state, physics 6 (+- core error)', p_qvc0_porosity with lines dt 2 lw 2 lc rgb '#aa0000' title 'paper: 0.338 (its sphere), steady after about 2 s', NaN with points pt 6 ps 2 lc rgb '#aa0000' notitle"
