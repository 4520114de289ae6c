#!/usr/bin/env bash
# The paper's Figs. 14 and 15 for the gradings' runs: the grading curves drawn against the
# requested ones, and n(mu_c) on the core with the fits.
#   scripts/studies/gradings/figures.sh OUT_ROOT FIG_DIR
set -euo pipefail
root=$(realpath "${1:?usage: figures.sh OUT_ROOT FIG_DIR}")
mkdir -p "$2"
fig=$(realpath "$2")
plot_n="" plot_fit="" plot_grading="" k=0
for g in U153 A B C; do
  [ -f "$root/$g/loose/grading.csv" ] || continue
  k=$((k + 1))
  plot_grading+="'$root/$g/loose/grading.csv' using 1:2 with lines lc $k lw 2 title '$g requested', '' using 1:3 with lines lc $k dt 2 title '$g drawn', "
  s="$root/$g/summary.json"
  [ -f "$s" ] || continue  # a run still going: its grading only
  python3 - "$s" > "$fig/gradings_sweep_$g.dat" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for r in s["sweep"]:
    print(r["mu_c"], r["porosity"], r["porosity_standard_error"] or 0.0)
PY
  fit=$(python3 -c "import json,sys; f=json.load(open('$s'))['fit']; print(f\"{f['a']} - {f['b']}*exp(-{f['c']}*x)\")")
  plot_n+="'gradings_sweep_$g.dat' using 1:2:3 with yerrorbars lc $k pt 7 title '$g', $fit with lines lc $k notitle, "
done
cd "$fig"
gnuplot <<GP
set terminal pngcairo size 800,560 font 'sans,11'
set grid
set datafile separator whitespace
set output 'gradings_porosity_vs_friction.png'
set xlabel 'mu_c'
set ylabel 'core porosity n'
set key outside right
plot [-0.02:0.85] ${plot_n%, }
set output 'gradings_curves.png'
set datafile separator ','
set logscale x
set xlabel 'size (mm)'
set ylabel 'percent passing by mass'
set key bottom right
plot [1:20] ${plot_grading%, }
GP
echo "figures: $fig/gradings_porosity_vs_friction.png, $fig/gradings_curves.png"
