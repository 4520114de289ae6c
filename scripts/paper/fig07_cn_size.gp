# The paper's Fig. 7: CN against d/d_min in the loose state, with the exponential fit.
load 'scripts/paper/common.gp'
set title "Fig. 7: CN against d/d_min, loose state, full box (drpack: fits per seed)"
set xlabel 'd / d_min'
set ylabel 'mean CN of the size class'
set xrange [1:3]
set key top left
dmax = 6.5 / 3.0
c1(x) = d_cnsize_A1 * exp(d_cnsize_B1 * x)
c2(x) = d_cnsize_A2 * exp(d_cnsize_B2 * x)
c3(x) = d_cnsize_A3 * exp(d_cnsize_B3 * x)
in(x) = x <= dmax ? 1 : NaN
out_(x) = x > dmax ? 1 : NaN
set label 1 "paper: exponential, R2 0.987;\nits coefficients are in its figure only" at graph 0.45, graph 0.15
set arrow 1 from dmax, graph 0 to dmax, graph 1 nohead dt 3 lc rgb '#777777'
set samples 200
bins = have('u153_cn_size_loose.dat') ? "plot data.'/u153_cn_size_loose.dat' using 1:($4 > 0 ? $2 : NaN) with points pt 7 lc 1 title 'drpack, seed 1: size classes in the fit', '' using 1:($4 > 0 ? NaN : $2) with points pt 6 lc 1 title 'fewer than 10 spheres'," : "plot"
eval bins." c1(x) * in(x) lc 1 lw 2 title 'drpack fit, seed 1', c1(x) * out_(x) lc 1 dt 2 notitle, c2(x) * in(x) lc 2 lw 2 title 'seed 2', c2(x) * out_(x) lc 2 dt 2 notitle, c3(x) * in(x) lc 3 lw 2 title 'seed 3 (dashed: beyond d_max / d_min = 2.17)', c3(x) * out_(x) lc 3 dt 2 notitle"
