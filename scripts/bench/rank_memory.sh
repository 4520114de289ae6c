#!/usr/bin/env bash
# Each MPI rank's peak resident set through the LAMMPS engine's compaction bench (the bed of
# bench_lammps_engine.sh: 229 344 spheres under the servo platen), at 1 and 2 ranks: docs/PERFORMANCE.md,
# "Where rank 0's memory goes". Rank 0 reports its own peak in the bench's JSON; every rank's
# VmHWM is read from /proc every 0.2 s from outside, and the largest seen is printed per rank.
# The breakdown by stage of the run (libraries, specimen, after LAMMPS's first run) needs the
# temporary prints of scripts/bench/memory_trace.patch (`git apply` it, rebuild, run this, revert):
# they print VmHWM and VmRSS to stderr, kept in DIR/ranksN.err.
#   scripts/bench/rank_memory.sh [STEPS] [DIR]     (about 7 minutes; the machine otherwise idle)
# TILE=2 takes a quarter of the bed (57 336 spheres): two sizes give the memory per sphere added
# (the slope), apart from what a process holds whatever the bed (libraries, MPI).
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-1000} dir=${2:-$(mktemp -d)} tile=${TILE:-4}
bin=${DRPACK:-build/drpack}
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
mkdir -p "$dir"
for ranks in 1 2; do
  OMP_NUM_THREADS=1 mpirun "${root[@]}" --oversubscribe -np "$ranks" "$bin" bench \
    --packing bench/data/u153_full_compacted.csv --tile "$tile" --steps "$steps" --json --platen-kpa 14 \
    --engine lammps >"$dir/ranks$ranks.json" 2>"$dir/ranks$ranks.err" &
  launcher=$!
  declare -A peak=()
  while kill -0 "$launcher" 2>/dev/null; do
    for pid in $(pgrep -f -- "^$bin bench --packing" || true); do
      kb=$(awk '/^VmHWM/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
      [ -n "$kb" ] && [ "$kb" -gt "${peak[$pid]:-0}" ] && peak[$pid]=$kb
    done
    sleep 0.2
  done
  wait "$launcher"
  echo "# $ranks rank(s): $(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['engine'], 'rank 0 peak', round(j['peak_resident_bytes_per_sphere']), 'bytes per sphere')" "$dir/ranks$ranks.json")"
  for pid in "${!peak[@]}"; do echo "  process $pid: largest VmHWM ${peak[$pid]} kB"; done
  unset peak
done
echo "# raw output in $dir"
