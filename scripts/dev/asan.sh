#!/usr/bin/env bash
# The unit and verification tests under AddressSanitizer and UndefinedBehaviorSanitizer (g++),
# less the verification tier's four longest single-sphere runs.
#   scripts/dev/asan.sh [BUILD_DIR]
# Any report fails the run: UBSan is made fatal, ASan is fatal already. Leak checking stays on.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-asan}
scripts/deps.sh
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 -g1: about half the build time of -O2 -g, with stack traces that still name file and line.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DDRPACK_BUILD_BENCH=OFF -DDRPACK_PYTHON=OFF >/dev/null
ninja -C "$build" drpack_unit_tests drpack_verification_tests
export OMP_NUM_THREADS=2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=67"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"$build"/tests/drpack_unit_tests --gtest_brief=1
# Less four long single-sphere integrations (200 000 steps each, 53 of the tier's 100 s under
# ASan): their short siblings run the same code (the sliding and rolling laws, the static
# overlaps of the floor and the curved wall) through the same memory.
long_runs="SlidingToRolling.*:RollingResistance.RollingSphere*:HertzMindlin.StaticOverlap*:CylinderWall.StaticOverlap*"
# The LAMMPS engine's tests (where it is built) run with leak checking off: Open MPI, hwloc and
# LAMMPS keep their start-up allocations to the end (about 120 kB in 3 000 blocks), which LSan
# reports as leaks of theirs. ASan's and UBSan's other checks stay on for them.
lammps_runs="Engines/*lammps:LammpsEngineChunks.*"
# The verification tier in two halves side by side, one thread each (gtest's sharding): 69 s in
# one process, most of it single-sphere integrations that one thread runs as fast as two.
shard() {
  OMP_NUM_THREADS=1 GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=$1 \
    "$build"/tests/drpack_verification_tests --gtest_brief=1 --gtest_filter="-$long_runs:$lammps_runs"
}
shard 0 &
first=$!
shard 1
wait "$first"
ASAN_OPTIONS="detect_leaks=0:abort_on_error=0:exitcode=67" \
  "$build"/tests/drpack_verification_tests --gtest_brief=1 --gtest_filter="$lammps_runs"
echo "ASan+UBSan: unit and verification tests passed with no report"
