# The paper's Fig. 10 and eq. (7): porosity against mu_c, n = a - b exp(-c mu_c).
load 'scripts/paper/common.gp'
set title "Fig. 10: porosity after QVC against mu_c, full box, U153"
set xlabel 'mu_c (friction during compaction)'
set ylabel 'porosity'
set xrange [-0.02:0.82]
set key bottom right
set samples 300
paper(x) = p_eq7_a - p_eq7_b * exp(-p_eq7_c * x)
core(x) = d_fit_a - d_fit_b * exp(-d_fit_c * x)
sph(x) = s_fit_a - s_fit_b * exp(-s_fit_c * x)
f = data.'/u153_full_sweep.dat'
plot f using 1:2:3 with yerrorbars pt 7 lc 1 title 'drpack: core +- error', core(x) lw 2 lc 1 title 'drpack: fit on the core', \
     f using 1:4 with points pt 6 ps 1.5 lc 2 title "drpack: the paper's sphere", sph(x) lw 1 dt 4 lc 2 title "fit on drpack's sphere (tables.py)", \
     paper(x) lw 2 dt 2 lc rgb '#aa0000' title 'paper eq. (7): 0.4016 - 0.0634 exp(-6.008 mu_c)'
