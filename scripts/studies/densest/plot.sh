#!/usr/bin/env bash
# The paper's Figs. 8 and 9 beside drpack's, from the data scripts/studies/densest/run.sh committed under
# docs/data/densest/ (BOX: reduced or full): the vibration table's core porosity and CN (cycle
# means) against time, and QVC mu_c = 0's core porosity against time, each with the paper's
# converged value (Fig. 8: 0.340 after about 25 s; Fig. 9: 0.338 after about 2 s) as a line.
#   scripts/studies/densest/plot.sh [BOX]   -> docs/figures/densest_fig8_BOX.png, densest_fig9_BOX.png
set -euo pipefail
cd "$(dirname "$0")/../../.."
box=${1:-reduced}
data=docs/data/densest/$box
qvc_n=$(python3 -c "import json; print(json.load(open('${data}_summary.json'))['qvc_mu0']['core_porosity'])")
gnuplot <<GP
set terminal pngcairo size 800,560 font 'sans,11'
set datafile separator ','
set grid
set key top right
set output 'docs/figures/densest_fig8_$box.png'
set title 'Vibration table, 0.64 mm at 60 Hz, 14 kPa ($box box): core, cycle means'
set xlabel 'time (s)'
set ylabel 'core porosity'
set yrange [0.335:0.42]
set y2range [4.6:7.0]
set y2label 'CN (measurement sphere)'
set ytics nomirror
set y2tics
plot '${data}_vibration_cycles.csv' using 2:3 every ::1 with lines lw 1 title 'drpack: core porosity', \
     '${data}_vibration_windows.csv' using ((\$1+\$2)/2):3:4 every ::1 with yerrorbars pt 7 title 'drpack: half-second means +- core error', \
     '${data}_vibration_cycles.csv' using 2:5 every ::1 axes x1y2 with lines lc rgb '#999999' title 'drpack: CN', \
     0.340 with lines dt 2 lw 2 title 'paper Fig. 8: 0.340 after about 25 s', \
     $qvc_n with lines dt 3 lw 2 title 'drpack: QVC mu_c = 0, same loose state'
set output 'docs/figures/densest_fig9_$box.png'
set title 'QVC, mu_c = 0, 14 kPa servo ($box box): core'
unset y2label
unset y2tics
set autoscale y
plot '${data}_qvc_series.csv' using 1:2 every ::1 with lines lw 2 title 'drpack: core porosity', \
     0.338 with lines dt 2 lw 2 title 'paper Fig. 9: 0.338 after about 2 s'
GP
echo "docs/figures/densest_fig8_$box.png docs/figures/densest_fig9_$box.png"
