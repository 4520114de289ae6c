# The paper's Fig. 5: mean CN against the measurement sphere's diameter, loose state.
load 'scripts/paper/common.gp'
set title "Fig. 5: loose CN in spheres at (50, 50, 42.5) mm, full box (drpack: seed 1)"
set xlabel 'sphere diameter / d_max'
set ylabel 'mean CN'
set yrange [4.8:6.2]
set arrow 1 from p_rev_dmax, graph 0 to p_rev_dmax, graph 1 nohead dt 2 lw 2 lc rgb '#aa0000'
set label 1 at p_rev_dmax, p_table2_cn1 point pt 6 ps 2 lc rgb '#aa0000'
set label 2 at p_rev_dmax, p_table2_cn2 point pt 6 ps 2 lc rgb '#aa0000'
set label 3 at p_rev_dmax, p_table2_cn3 point pt 6 ps 2 lc rgb '#aa0000'
set key bottom right
plot data.'/u153_rev.dat' using 1:3 with linespoints pt 7 lc 1 title 'drpack, seed 1', \
     NaN with points pt 6 ps 2 lc rgb '#aa0000' title 'paper, Table 2 (5.345, 5.363, 5.353)', \
     NaN with lines dt 2 lw 2 lc rgb '#aa0000' title "paper: the REV is above 4.5 d_max"
