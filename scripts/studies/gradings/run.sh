#!/usr/bin/env bash
# The paper's section 3.5 in the reduced boxes: U153 (examples/reduced_box.toml) and gradings A, B and C
# (examples/grading_*.toml), one after the other, then the side-by-side table and the figures.
#   scripts/studies/gradings/run.sh OUT_ROOT [THREADS]
# Each run is resumable: the same command again continues from the last checkpoint.
set -euo pipefail
cd "$(dirname "$0")/../../.."
root=${1:?usage: scripts/studies/gradings/run.sh OUT_ROOT [THREADS]}
threads=${2:-1}
mkdir -p "$root"
for g in U153 A B C; do
  case_file=examples/grading_$g.toml
  [ "$g" = U153 ] && case_file=examples/reduced_box.toml
  start=$(date +%s)
  ./build/drpack run "$case_file" -o "$root/$g" --threads "$threads"
  echo "$g wall_s=$(( $(date +%s) - start ))" >> "$root/times.txt"
done
python3 scripts/studies/gradings/table.py "$root"
scripts/studies/gradings/figures.sh "$root" docs/figures
