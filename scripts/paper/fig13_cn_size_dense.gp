# The paper's Fig. 13: CN against d/d_min in the densest state (only when a run gave the data).
load 'scripts/paper/common.gp'
set title "Fig. 13: CN against d/d_min at mu_c = 0, full box (paper: exponential, no numbers)"
set xlabel 'd / d_min'
set ylabel 'mean CN of the size class'
set key top left
f = data.'/u153_cn_size_dense.dat'
plot f using 1:($4 > 0 ? $2 : NaN) with points pt 7 lc 1 title 'drpack: size classes in the fit', \
     f using 1:($4 > 0 ? NaN : $2) with points pt 6 lc 1 title 'fewer than 10 spheres'
