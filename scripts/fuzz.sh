#!/usr/bin/env bash
# Runs the readers' mutation fuzzer (tests/fuzz/fuzz_readers.cpp) for SECONDS on each reader,
# two at a time. A finding is saved as tests/fuzz/corpus/KIND/crash-KIND-N and fails the run.
#   scripts/fuzz.sh [SECONDS] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600} seed=${2:-1}
scripts/build.sh >/dev/null
status=0
run() { build/tests/drpack_fuzz "$1" "tests/fuzz/corpus/$1" "$seconds" "$seed" || status=1; }
run case & run csv & wait
run lammps & run yade & wait
run vtp & run drpk & wait
exit $status
