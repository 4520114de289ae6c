# The paper's Fig. 11 and eq. (8): mean CN against mu_c, CN = a + b exp(-c mu_c).
load 'scripts/paper/common.gp'
set title "Fig. 11: mean CN after QVC against mu_c, full box, U153"
set xlabel 'mu_c (friction during compaction)'
set ylabel 'mean CN'
set xrange [-0.02:0.82]
set key top right
set samples 300
paper(x) = p_eq8_a + p_eq8_b * exp(-p_eq8_c * x)
core(x) = d_cn_fit_a + d_cn_fit_b * exp(-d_cn_fit_c * x)
plot data.'/u153_full_sweep.dat' using 1:5 with points pt 7 lc 1 title 'drpack: core', core(x) lw 2 lc 1 title 'drpack: fit', \
     paper(x) lw 2 dt 2 lc rgb '#aa0000' title 'paper eq. (8): 5.392 + 1.471 exp(-5.750 mu_c)'
