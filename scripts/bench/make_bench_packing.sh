#!/usr/bin/env bash
# Makes bench/data/u153_full_settled.csv, the settled packing `drpack bench` and the LAMMPS peer
# time: the loose state of the paper's full case (about 14 300 spheres), by a deposition run.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/build.sh >/dev/null
./build/drpack deposit examples/paper.toml -o runs/paper
./build/drpack export runs/paper/loose/state.drpk --format csv -o bench/data/u153_full_settled.csv
