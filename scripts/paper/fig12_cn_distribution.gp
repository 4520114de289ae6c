# The paper's Fig. 12: the CN histogram against mu_c (only when a run of scripts/paper/run.sh gave the data).
load 'scripts/paper/common.gp'
f = data.'/u153_sweep_cn_histogram.dat'
set title "Fig. 12: CN of the spheres in the 4.5 d_max sphere, each mu_c, full box"
set xlabel 'CN'
set ylabel 'spheres'
set key top right
cols = system("awk '/^# columns:/{print; exit}' '".f."'")
ncol = words(cols) - 2
plot for [k=2:ncol] f using 1:k with linespoints title word(cols, k + 2)
