#!/usr/bin/env bash
# drpack against LIGGGHTS 3.8, the fastest peer here (../shared/reference/PEERS.md), in the same
# run on one settled bed: LIGGGHTS runs the deck drpack writes for the bed (its mapping of Table 1,
# docs/decks.md) for STEPS steps; `drpack bench` times the same bed at the same time step. Each
# engine at 1 and 2 threads / processes, REPEATS times, interleaved; prints one JSON line per run
# and the medians with the ratios (docs/PERFORMANCE.md).
#   scripts/bench/bench_liggghts.sh STATE.drpk [TILE] [STEPS] [REPEATS]
# TILE lays TILE x TILE copies of the bed side by side in a box that much wider, for both engines
# (as `drpack bench --tile`).
set -euo pipefail
cd "$(dirname "$0")/../.."
state=$1
tile=${2:-1}
steps=${3:-2000}
repeats=${4:-3}
command -v liggghts >/dev/null || { echo "LIGGGHTS missing: apt-get install liggghts"; exit 1; }
work=$(mktemp -d)
./build/drpack export "$state" --format liggghts-deck -o "$work/deck" >"$work/export.log" 2>&1 ||
  { cat "$work/export.log"; exit 1; }
# Tile the deck's specimen and widen its side walls; a second copy splits the domain along x for
# two processes (the bed fills only the lower part of the box, so a split in z leaves one idle).
python3 - "$work/deck" "$tile" <<'PY'
import re, sys
deck, n = sys.argv[1], int(sys.argv[2])
lines = open(f"{deck}/specimen.data").read().split("\n")
box = {}
for l in lines:
    m = re.match(r"\s*(\S+)\s+(\S+)\s+([xyz])lo\s+[xyz]hi", l)
    if m:
        box[m.group(3)] = (float(m.group(1)), float(m.group(2)))
lx, ly = box["x"][1] - box["x"][0], box["y"][1] - box["y"][0]
start = next(i for i, l in enumerate(lines) if l.startswith("Atoms")) + 2
end = next(i for i in range(start, len(lines)) if not lines[i].strip())  # the velocities follow: a bed at rest
atoms = [l.split() for l in lines[start:end]]
out, k = [], 0
for a in range(n):
    for b in range(n):
        for t in atoms:
            k += 1
            x, y = float(t[4]) + a * lx, float(t[5]) + b * ly
            out.append(f"{k} {t[1]} {t[2]} {t[3]} {x!r} {y!r} {t[6]}")
head = []
for l in lines[:start]:
    l = re.sub(r"^\d+ atoms", f"{k} atoms", l)
    l = re.sub(r"^(\S+) (\S+) xlo xhi", lambda m: f"{m.group(1)} {box['x'][0] + n * lx!r} xlo xhi", l)
    l = re.sub(r"^(\S+) (\S+) ylo yhi", lambda m: f"{m.group(1)} {box['y'][0] + n * ly!r} ylo yhi", l)
    head.append(l)
open(f"{deck}/specimen.data", "w").write("\n".join(head + out) + "\n")
script = open(f"{deck}/in.liggghts").read()
script = re.sub(r"(side_x1 .* xplane) \S+", lambda m: f"{m.group(1)} {box['x'][0] + n * lx!r}", script)
script = re.sub(r"(side_y1 .* yplane) \S+", lambda m: f"{m.group(1)} {box['y'][0] + n * ly!r}", script)
open(f"{deck}/in.liggghts", "w").write(script)
open(f"{deck}/in2.liggghts", "w").write(script.replace("units si", "units si\nprocessors 2 1 1", 1))
PY
dt=$(awk '$1 == "timestep" {print $2}' "$work/deck/in.liggghts")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
liggghts_run() {  # $1 = processes
  local input=in.liggghts
  [ "$1" -gt 1 ] && input=in2.liggghts
  (cd "$work/deck" && mpirun -np "$1" --oversubscribe liggghts -in "$input" -var hold "$steps" \
    -log log.bench -screen none >/dev/null)
  local line
  line=$(grep "^Loop time" "$work/deck/log.bench" | tail -1)
  python3 -c "
import sys; w = sys.argv[1].split(); loop, atoms = float(w[3]), int(w[11]); steps = int(w[8])
import json; print(json.dumps({'engine': 'liggghts', 'threads': $1, 'particles': atoms, 'steps': steps,
  'wall_seconds': loop, 'particle_steps_per_second': atoms * steps / loop}))" "$line"
}
drpack_run() {  # $1 = threads
  ./build/drpack bench --packing "$state" --tile "$tile" --threads "$1" --steps "$steps" --time-step "$dt" \
    --json | python3 -c "import json,sys; d=json.load(sys.stdin); d['engine']='drpack'; print(json.dumps(d))"
}
results="$work/results.jsonl"
for r in $(seq "$repeats"); do
  for t in 1 2; do
    drpack_run "$t" | tee -a "$results"
    liggghts_run "$t" | tee -a "$results"
  done
done
python3 - "$results" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
med = {(e, t): statistics.median([r["particle_steps_per_second"] for r in rows if r["engine"] == e and r["threads"] == t])
       for e in ("drpack", "liggghts") for t in (1, 2)}
n = {e: {r["particles"] for r in rows if r["engine"] == e} for e in ("drpack", "liggghts")}
print(f"spheres: drpack {sorted(n['drpack'])}, LIGGGHTS {sorted(n['liggghts'])}")
for (e, t), m in med.items():
    print(f"| {e} | {t} | {m:.3e} |")
print(f"drpack / LIGGGHTS, 1 thread vs 1 process: {med[('drpack', 1)] / med[('liggghts', 1)]:.2f}")
print(f"drpack / LIGGGHTS, 2 threads vs 2 processes: {med[('drpack', 2)] / med[('liggghts', 2)]:.2f}")
print(f"2 / 1: drpack {med[('drpack', 2)] / med[('drpack', 1)]:.2f}, LIGGGHTS {med[('liggghts', 2)] / med[('liggghts', 1)]:.2f}")
PY
rm -rf "$work"
