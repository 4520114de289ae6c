#!/usr/bin/env bash
# The cost per particle-step and the memory per sphere from 2k to about 1M spheres: the settled
# reduced bed (1 827 spheres), the settled full bed (14 334), and the full bed tiled 3 x 3
# (129 006) and 8 x 8 (917 376) across a box that many times wider (`drpack bench --tile`).
# Each size runs in its own process (peak resident memory is per process), at 1 and 2 threads,
# dt 1e-6 s as the peers. Prints one JSON line per run; docs/PERFORMANCE.md has the table.
# Usage: scripts/bench/scaling.sh [REPEATS]   (about 10 minutes on the 2-core machine with 1 repeat)
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-1}
bin=build/drpack
run() {  # packing tile steps threads
  OMP_NUM_THREADS=$4 "$bin" bench --packing "$1" --tile "$2" --steps "$3" --threads "$4" --json
}
for ((k = 0; k < repeats; ++k)); do
  for threads in 1 2; do
    run bench/data/u153_reduced_settled.csv 1 20000 "$threads"
    run bench/data/u153_full_settled.csv 1 4000 "$threads"
    run bench/data/u153_full_settled.csv 3 500 "$threads"
    run bench/data/u153_full_settled.csv 8 100 "$threads"
  done
done
