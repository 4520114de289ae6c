# The paper's Fig. 6: the CN histogram of the loose state, three seeds.
load 'scripts/paper/common.gp'
f = data.'/u153_cn_histogram.dat'
stats f using 2 nooutput
t1 = STATS_sum
stats f using 3 nooutput
t2 = STATS_sum
stats f using 4 nooutput
t3 = STATS_sum
set title "Fig. 6: CN of the spheres centred in the 4.5 d_max sphere, loose state, full box"
set xlabel 'CN'
set ylabel 'share of the spheres'
set xrange [-0.5:22]
set yrange [0:*]
set boxwidth 0.27
set style fill solid 0.6 border -1
set arrow 1 from p_fig6_cn_min, graph 0 to p_fig6_cn_min, graph 1 nohead dt 2 lw 2 lc rgb '#aa0000'
set arrow 2 from p_fig6_cn_max, graph 0 to p_fig6_cn_max, graph 1 nohead dt 2 lw 2 lc rgb '#aa0000'
set label 1 "paper: smallest CN 3, most 4-6, some 21 (text; no counts)" at graph 0.42, graph 0.6
plot f using ($1-0.27):($2/t1) with boxes lc 1 title 'drpack, seed 1', \
     f using 1:($3/t2) with boxes lc 2 title 'drpack, seed 2', \
     f using ($1+0.27):($4/t3) with boxes lc 3 title 'drpack, seed 3', \
     NaN with lines dt 2 lw 2 lc rgb '#aa0000' title 'paper: CN 3 and 21'
