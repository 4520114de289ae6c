# The paper's Fig. 4: porosity against the measurement sphere's diameter, loose state.
load 'scripts/paper/common.gp'
set title "Fig. 4: loose porosity in spheres at (50, 50, 42.5) mm, full box"
set xlabel 'sphere diameter / d_max'
set ylabel 'porosity'
set yrange [0.25:0.44]
set arrow 1 from p_rev_dmax, graph 0 to p_rev_dmax, graph 1 nohead dt 2 lw 2 lc rgb '#aa0000'
set label 1 at p_rev_dmax, p_table2_n1 point pt 6 ps 2 lc rgb '#aa0000'
set label 2 at p_rev_dmax, p_table2_n3 point pt 6 ps 2 lc rgb '#aa0000'
set key bottom right
f = data.'/u153_rev.dat'
plot f using 1:2 with linespoints pt 7 lc 1 title 'drpack, seed 1', \
     f using 1:5 with linespoints pt 5 lc 2 title 'drpack, seed 2', \
     f using 1:6 with linespoints pt 9 lc 3 title 'drpack, seed 3', \
     NaN with points pt 6 ps 2 lc rgb '#aa0000' title 'paper, Table 2 (its 3 runs: 0.408, 0.408, 0.406)', \
     NaN with lines dt 2 lw 2 lc rgb '#aa0000' title "paper: the REV is above 4.5 d_max"
