#!/usr/bin/env bash
# The unit and verification tests under ThreadSanitizer, with 2 OpenMP threads.
#   scripts/dev/tsan.sh [BUILD_DIR]
# GCC's libgomp is not instrumented, so TSan would report its barriers as races. This uses
# clang 16 with LLVM's libomp and its Archer tool, which tells TSan what OpenMP synchronises.
# KMP_BLOCKTIME=0 makes idle OpenMP threads sleep at once (spinning under TSan is very slow).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-tsan}
scripts/deps.sh
for p in clang-16 libomp-16-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || { sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo";
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "$p"; }
done
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-16 \
  -DCMAKE_CXX_FLAGS=-fsanitize=thread -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
  -DDRPACK_BUILD_BENCH=OFF -DDRPACK_PYTHON=OFF >/dev/null
ninja -C "$build" drpack_unit_tests drpack_verification_tests
export OMP_NUM_THREADS=2 KMP_BLOCKTIME=0
export OMP_TOOL_LIBRARIES=/usr/lib/llvm-16/lib/libarcher.so ARCHER_OPTIONS=verbose=1
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=0 exitcode=66"
log=$(mktemp)
status=0
"$build"/tests/drpack_unit_tests >"$log" 2>&1 || status=$?
"$build"/tests/drpack_verification_tests >>"$log" 2>&1 || status=$?
grep -q "Archer detected OpenMP application with TSan" "$log" || { echo "Archer was not loaded"; exit 1; }
races=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
grep -E "^\[  (PASSED|FAILED) " "$log"
echo "ThreadSanitizer warnings: $races (log: $log)"
[ "$races" -eq 0 ] && [ "$status" -eq 0 ]
