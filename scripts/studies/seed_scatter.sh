#!/usr/bin/env bash
# The loose state of a case for several seeds, and the scatter of its core and sphere porosity
# beside the errors each run reports (docs/RESULTS.md, "How good is the error estimate?").
#   scripts/studies/seed_scatter.sh examples/reduced_box.toml 1 9 [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
case_file=$1 first=$2 last=$3 out=${4:-runs/seeds}
mkdir -p "$out"
for seed in $(seq "$first" "$last"); do
  sed "s/^seed = .*/seed = $seed/; s#\"\.\./data/#\"$PWD/data/#" "$case_file" > "$out/case_$seed.toml"
  ${DRPACK:-./build/drpack} deposit "$out/case_$seed.toml" -o "$out/seed_$seed" > "$out/seed_$seed.log" 2>&1
done
python3 - "$out" "$first" "$last" <<'PY'
import json, statistics as st, sys
out, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
core, core_se, sph, sph_sp = [], [], [], []
for s in range(first, last + 1):
    a = json.load(open(f"{out}/seed_{s}/loose/result.json"))["analysis"]
    core.append(a["core"]["porosity"]); core_se.append(a["core"]["standard_error"])
    sph.append(a["measurement_sphere"]["porosity"]); sph_sp.append(a["measurement_sphere"]["spread"])
    print(f"seed {s}: core {core[-1]:.4f} +- {core_se[-1]:.4f}, sphere {sph[-1]:.4f} +- {sph_sp[-1]:.4f}")
rms = lambda v: (sum(x * x for x in v) / len(v)) ** 0.5
print(f"core: scatter over seeds {st.stdev(core):.4f}, reported error (rms) {rms(core_se):.4f}")
print(f"sphere: scatter over seeds {st.stdev(sph):.4f}, reported spread (rms) {rms(sph_sp):.4f}")
PY
