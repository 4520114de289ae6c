#!/usr/bin/env bash
# drpack's own engine against its LAMMPS engine on the same bed of about 230 000 spheres: the
# settled full bed tiled 4 x 4 (`drpack bench --tile 4`; the seams where the walls were settle
# while it runs, a deposition's last stage). drpack's engine on 1 and 2 threads, the LAMMPS
# engine on 1 and 2 MPI ranks (mpirun), each in its own process, dt 1e-6 s, 2 000 warm-up steps
# then STEPS timed, the LAMMPS engine in the blocks a stage runs it in (the core's porosity
# measured on every rank every 2 048 steps, as a stage's checks; the state gathered at the end). One JSON line per run; docs/PERFORMANCE.md has the table. Memory: the peak resident
# set of drpack's process (rank 0), and LAMMPS's own per-rank figure from its log.
# MODE (default settling) puts QVC's servo platen on the bed at 14 kPa (`--platen-kpa 14`) in the
# other two, so that the LAMMPS engine runs a compaction's 64-step blocks and reports drpack's share
# of them:
# - approach: on the settled bed, the platen pushing its top spheres ahead at its top speed (a
#   compaction's start);
# - compaction: on bench/data/u153_full_compacted.csv, the full box's QVC mu_c = 0 end state
#   (`drpack export` of docs/data/densest's run at 83220a6, the paper case's seed 1), the platen
#   holding 14 kPa on it (a compaction's steady part).
# Usage: scripts/bench/bench_lammps_engine.sh [STEPS] [settling|approach|compaction]
#        (about 8 minutes on the 2-core machine)
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-1000} mode=${2:-settling}
bin=${DRPACK:-build/drpack}
packing=bench/data/u153_full_settled.csv platen=()
case $mode in
  settling) ;;
  approach) platen=(--platen-kpa 14) ;;
  compaction) packing=bench/data/u153_full_compacted.csv platen=(--platen-kpa 14) ;;
  *) echo "MODE must be settling, approach or compaction" >&2; exit 2 ;;
esac
bed=(--packing "$packing" --tile 4 --steps "$steps" --json "${platen[@]}")
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
log=${TMPDIR:-/tmp}/drpack-bench-lammps.log
for threads in 1 2; do
  OMP_NUM_THREADS=$threads "$bin" bench "${bed[@]}" --threads "$threads"
done
for ranks in 1 2; do
  OMP_NUM_THREADS=1 mpirun "${root[@]}" --oversubscribe -np "$ranks" "$bin" bench "${bed[@]}" --engine lammps
  grep -m1 "Per MPI rank memory" "$log" | sed "s/^/# $ranks ranks, LAMMPS: /"
done
