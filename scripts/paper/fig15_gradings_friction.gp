# The paper's Fig. 15: porosity against mu_c for gradings A, B and C with the fits.
load 'scripts/paper/common.gp'
set title "Fig. 15: porosity after QVC against mu_c, gradings A, B, C (drpack: core; solid: drpack fits)"
set xlabel 'mu_c (friction during compaction)'
set ylabel 'porosity'
set xrange [-0.02:0.82]
set key bottom right
set samples 300
pA(x) = p_A_a - p_A_b * exp(-p_A_c * x)
pB(x) = p_B_a - p_B_b * exp(-p_B_c * x)
pC(x) = p_C_a - p_C_b * exp(-p_C_c * x)
rA(x) = g_reduced_A_a - g_reduced_A_b * exp(-g_reduced_A_c * x)
rB(x) = g_reduced_B_a - g_reduced_B_b * exp(-g_reduced_B_c * x)
rC(x) = g_reduced_C_a - g_reduced_C_b * exp(-g_reduced_C_c * x)
full = ""
do for [g in "A B C"] {
  if (have('gradings_full_'.g.'_sweep.dat')) {
    k = g eq "A" ? 1 : (g eq "B" ? 2 : 3)
    full = full.sprintf("'%s/gradings_full_%s_sweep.dat' using 1:2:3 with yerrorbars pt 5 lc %d title '%s, full box', g_full_%s_a - g_full_%s_b * exp(-g_full_%s_c * x) lw 3 lc %d notitle, ", data, g, k, g, g, g, g, k)
  }
}
eval "plot ".full." data.'/gradings_reduced_A_sweep.dat' using 1:2:3 with yerrorbars pt 7 lc 1 title 'A, reduced box', rA(x) lw 2 lc 1 notitle, pA(x) lw 2 dt 2 lc 1 title 'A, paper', data.'/gradings_reduced_B_sweep.dat' using 1:2:3 with yerrorbars pt 7 lc 2 title 'B, reduced box', rB(x) lw 2 lc 2 notitle, pB(x) lw 2 dt 2 lc 2 title 'B, paper', data.'/gradings_reduced_C_sweep.dat' using 1:2:3 with yerrorbars pt 7 lc 3 title 'C, reduced box (75 x 75 mm)', rC(x) lw 2 lc 3 notitle, pC(x) lw 2 dt 2 lc 3 title 'C, paper'"
