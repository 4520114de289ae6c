#!/usr/bin/env bash
# A/B of two drpack binaries on the LAMMPS engine's compaction blocks, alternated so that the
# machine's slow and fast spells fall on both (docs/PERFORMANCE.md, "The fixed walls' loads read
# with the particles"): the full box's QVC mu_c = 0 end state tiled TILE x TILE under the servo
# platen at 14 kPa, on 1 and 2 MPI ranks. One JSON line per run: rate, drpack's share of the
# blocks, the platen's stress at the end (the same in both binaries where the walls move alike).
#   scripts/bench/lammps_ab.sh BINARY_A BINARY_B [TILE] [ROUNDS] [STEPS]
#   (tile 2, 2 rounds: about 6 minutes on 2 cores, the machine otherwise idle)
set -euo pipefail
cd "$(dirname "$0")/../.."
a=$1 b=$2 tile=${3:-2} rounds=${4:-2} steps=${5:-1000}
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
for round in $(seq "$rounds"); do
  for bin in "$a" "$b"; do
    for ranks in 1 2; do
      OMP_NUM_THREADS=1 mpirun "${root[@]}" --oversubscribe -np "$ranks" "$bin" bench \
        --packing bench/data/u153_full_compacted.csv --tile "$tile" --steps "$steps" --json \
        --platen-kpa 14 --engine lammps 2>/dev/null |
        python3 -c "import json, sys; j = json.load(sys.stdin); print(json.dumps({'round': $round, 'binary': sys.argv[1], 'ranks': $ranks, 'particles': j['particles'], 'rate': j['particle_steps_per_second'], 'share': j['drpack_share_of_advance'], 'platen_stress_pa': j['platen_stress_pa']}))" "$(basename "$bin")"
    done
  done
done
