#!/usr/bin/env bash
# Engine throughput, drpack against LAMMPS in the same run on this machine.
#   scripts/bench/bench.sh [PACKING.csv] [STEPS] [REPEATS]
# PACKING: a settled packing (x,y,z,r in m); default bench/data/u153_full_settled.csv, the
# loose state of examples/paper.toml (scripts/bench/make_bench_packing.sh remakes it).
# Runs drpack at 1 and 2 threads and LAMMPS at 1 and 2 MPI processes, REPEATS times each,
# interleaved, plus drpack at 1 thread pinned to each CPU, and prints the medians as a Markdown
# table plus JSON (docs/PERFORMANCE.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
packing=${1:-bench/data/u153_full_settled.csv}
steps=${2:-5000}
repeats=${3:-5}
scripts/build.sh >/dev/null
command -v lmp >/dev/null || { echo "LAMMPS missing: apt-get install lammps"; exit 1; }
work=$(mktemp -d)
./build/drpack export "$packing" --format lammps -o "$work/packing.data" >/dev/null 2>&1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results="$work/results.jsonl"
lammps() {  # $1 = processes; the box is the one drpack's last run inferred from the packing
  local log="$work/lammps.log" lx ly lz
  read -r lx ly lz < <(tail -1 "$results" | python3 -c "import json,sys; print(*json.load(sys.stdin)['box_m'])")
  mpirun -np "$1" --oversubscribe lmp -in bench/peers/lammps_bench.in -log "$log" -screen none \
    -var data "$work/packing.data" -var lx "$lx" -var ly "$ly" -var lz "$lz" -var steps "$steps" >/dev/null
  # The second "Loop time" is the timed run (the first is the 2000-step warm-up).
  local loop atoms
  loop=$(grep "^Loop time" "$log" | tail -1 | awk '{print $4}')
  atoms=$(grep "^Loop time" "$log" | tail -1 | awk '{print $12}')
  python3 -c "import json; print(json.dumps({'engine':'lammps','threads':$1,'particles':$atoms,'steps':$steps,'wall_seconds':$loop,'particle_steps_per_second':$atoms*$steps/$loop}))"
}
drpack() {  # $1 = threads, $2 = the CPU to pin a 1-thread run to (optional)
  local pin=()
  [ -n "${2:-}" ] && pin=(taskset -c "$2")
  "${pin[@]}" ./build/drpack bench --packing "$packing" --threads "$1" --steps "$steps" --json |
    python3 -c "import json,sys; d=json.load(sys.stdin); d['engine']='drpack'; d['cpu']='${2:-any}'; print(json.dumps(d))"
}
# The two vCPUs of a VM need not run at the same speed (docs/PERFORMANCE.md): one thread pinned
# to each CPU in turn measures both, so the 2-thread run can be set against their sum.
pinned=$(command -v taskset >/dev/null && [ "$(nproc)" -ge 2 ] && echo yes || true)
for r in $(seq "$repeats"); do
  for t in 1 2; do
    drpack "$t" >>"$results"
    lammps "$t" >>"$results"
  done
  if [ -n "$pinned" ]; then drpack 1 0 >>"$results"; drpack 1 1 >>"$results"; fi
done
python3 - "$results" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
med = {}
for e in ("drpack", "lammps"):
    for t in (1, 2):
        v = [r["particle_steps_per_second"] for r in rows
             if r["engine"] == e and r["threads"] == t and r.get("cpu", "any") == "any"]
        med[(e, t)] = (statistics.median(v), min(v), max(v), len(v))
pinned = {c: [r["particle_steps_per_second"] for r in rows if r.get("cpu") == c] for c in ("0", "1")}
# Which CPU is the slower one changes during a run, so pair the two pinned runs of each repeat.
pairs = list(zip(pinned["0"], pinned["1"]))
n = rows[0]["particles"]
print(f"| engine | threads/processes | particle-steps/s (median) | min | max | runs |")
print(f"|---|---|---|---|---|---|")
for (e, t), (m, lo, hi, k) in med.items():
    print(f"| {e} | {t} | {m:.3e} | {lo:.3e} | {hi:.3e} | {k} |")
print()
print(f"particles {n}; per-core ratio drpack/LAMMPS (1 thread vs 1 process): {med[('drpack',1)][0]/med[('lammps',1)][0]:.2f}")
print(f"drpack 2 threads / 1 thread: {med[('drpack',2)][0]/med[('drpack',1)][0]:.2f}")
print(f"drpack 2 threads / LAMMPS 2 processes: {med[('drpack',2)][0]/med[('lammps',2)][0]:.2f}")
print(f"LAMMPS 2 processes / 1 process: {med[('lammps',2)][0]/med[('lammps',1)][0]:.2f}")
if pairs:
    both = statistics.median([a + b for a, b in pairs])
    bound = statistics.median([(a + b) / max(a, b) for a, b in pairs])
    print("drpack 1 thread pinned to cpu0 / cpu1, each repeat: " +
          ", ".join(f"{a:.3e} / {b:.3e}" for a, b in pairs))
    print(f"drpack 2 threads / (cpu0 + cpu1 of the same repeat): {med[('drpack',2)][0]/both:.2f} (1.00: both CPUs fully used)")
    print(f"the most 2 threads / 1 thread could be on these CPUs (median over repeats): {bound:.2f}")
print(json.dumps({"particles": n, "medians": {f"{e}_{t}": m for (e, t), (m, *_ ) in med.items()}, "runs": rows}))
PY
rm -rf "$work"
