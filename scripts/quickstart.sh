#!/usr/bin/env bash
# The main job on the small default case: installs what is missing, builds, and runs the whole
# pipeline of examples/quick.toml (U153 in a periodic cell 6 x 6 x 15 cm, Dr = 0.8) into runs/quick.
# A rerun reuses finished stages and resumes an interrupted one.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
./build/drpack run examples/quick.toml -o "${1:-runs/quick}"
echo "done: see ${1:-runs/quick}/summary.json and ${1:-runs/quick}/report.md"
