#!/usr/bin/env bash
# Issue #30: the vibration table at the paper's 14 kPa against QVC mu_c = 0, from the same loose
# state, on the core. BOX is reduced (examples/reduced_box.toml, about 1 800 spheres) or full
# (examples/paper.toml, 14 334). The table runs to MAX_TIME simulated seconds (the paper's 25) or
# until its core porosity's trend is resolved (the vibration stop rule), then QVC mu_c = 0 runs
# on the same loose state (the stage cache shares it), with the walls' friction and without. Every stage checkpoints each minute and a
# rerun resumes it, so the same command continues after any interruption; the data (cycle means
# and windows) go to docs/data/densest/ through scripts/studies/densest/cycle_means.py.
#   scripts/studies/densest/run.sh [reduced|full] [MAX_TIME] [THREADS] [OUT]
# DRPACK names the binary (default build/drpack): a copy keeps a long run apart from rebuilds.
set -euo pipefail
cd "$(dirname "$0")/../../.."
box=${1:-reduced} max_time=${2:-25} threads=${3:-1} out=${4:-/work/runs/densest-$box}
case $box in
  reduced) example=examples/reduced_box.toml ;;
  full) example=examples/paper.toml ;;
  *) echo "BOX must be reduced or full" >&2; exit 2 ;;
esac
drpack=${DRPACK:-./build/drpack}
[ -x "$drpack" ] || scripts/build.sh
mkdir -p "$out"
# The example's case with the table switched on and run longer; its grading by absolute path.
sed -e 's/^enabled = false/enabled = true/' -e "s/^max_time = [0-9.]*\$/max_time = $max_time/" \
    -e "s|\"\\.\\./data/|\"$PWD/data/|" "$example" >"$out/case.toml.new"
cmp -s "$out/case.toml.new" "$out/case.toml" 2>/dev/null && rm "$out/case.toml.new" || mv "$out/case.toml.new" "$out/case.toml"
"$drpack" vibrate "$out/case.toml" -o "$out" --threads "$threads"
"$drpack" compact "$out/case.toml" --mu 0 -o "$out" --threads "$threads"
# A candidate for the densest state: QVC at mu_c = 0 with the walls frictionless too.
{ cat "$out/case.toml"; printf '\n[densest]\nmethod = "qvc_smooth_walls"\n'; } >"$out/smooth_walls.toml"
"$drpack" densest "$out/smooth_walls.toml" -o "$out" --threads "$threads"
python3 scripts/studies/densest/cycle_means.py "$out" "docs/data/densest/$box"
