#!/usr/bin/env bash
# The sweep on the LAMMPS engine under mpirun, its compactions one at a time over every rank
# (calibration.parallel_runs = 1) against side by side in groups of ranks (parallel_runs = G),
# from the same loose state: docs/lammps.md, "The sweep side by side". Prints one JSON line per
# run: the groups, the calibrate command's wall seconds, and each compaction's engine and wall
# seconds; the runs' folders stay in DIR.
#   scripts/bench/sweep_groups.sh CASE LOOSE_DIR [RANKS] [GROUPS] [DIR]
#   e.g. scripts/bench/sweep_groups.sh examples/quick_lammps.toml RUN/loose 2 2
# (the reduced box: about 20 minutes on 2 cores, the machine otherwise idle)
set -euo pipefail
cd "$(dirname "$0")/../.."
case_file=$(realpath "$1") loose=$(realpath "$2") ranks=${3:-2} groups=${4:-$ranks} dir=${5:-$(mktemp -d)}
bin=$(realpath "${DRPACK:-build/drpack}")
root=()
[ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
mkdir -p "$dir"
for g in 1 "$groups"; do
  out="$dir/groups_$g"
  rm -rf "$out" && mkdir -p "$out"
  cp -r "$loose" "$out/loose"
  # The case with its grading's path made absolute, and the sweep's parallel_runs set.
  sed -e "s#^csv = \"\([^/][^\"]*\)\"#csv = \"$(dirname "$case_file")/\1\"#" \
      -e '/^parallel_runs/d' -e "s#^\[calibration\]#[calibration]\nparallel_runs = $g#" \
      "$case_file" >"$out/case.toml"
  t0=$(date +%s.%N)
  OMP_NUM_THREADS=1 mpirun "${root[@]}" --oversubscribe -np "$ranks" "$bin" calibrate "$out/case.toml" \
    --threads 1 -o "$out" >"$out.log" 2>&1
  t1=$(date +%s.%N)
  grep -q "deposit seed 1: reusing loose" "$out.log" || { echo "the loose state was not reused: $out.log" >&2; exit 1; }
  python3 - "$out" "$g" "$ranks" "$t0" "$t1" "$("$bin" --version)" <<'PY'
import glob, json, sys
out, g, ranks, t0, t1, version = sys.argv[1:]
runs = {}
for path in sorted(glob.glob(out + "/compact/mu_*/result.json")):
    r = json.load(open(path))
    runs[path.split("/")[-2]] = {"engine": r["engine"], "wall_seconds": round(r["wall_seconds"], 1),
                                 "porosity": r["porosity_for_dr"], "porosity_se": r["porosity_for_dr_standard_error"]}
print(json.dumps({"ranks": int(ranks), "groups": int(g), "calibrate_wall_seconds": round(float(t1) - float(t0), 1),
                  "drpack": version, "compactions": runs}))
PY
done
