#!/usr/bin/env bash
# Each reader's libFuzzer target (tests/fuzz: case file, grading CSV, specimen CSV, LAMMPS data,
# YADE text, VTP, .drpk) for SECONDS, two at a time (one with FUZZ_JOBS=1), built into
# build-fuzz with clang 16 (clang 14 cannot compile libstdc++ 12's ranges) under ASan and UBSan.
# A finding (crash-*, timeout-*, leak-*, oom-*) is saved under build-fuzz/findings and fails the
# run. The committed corpus (tests/fuzz/corpus) is only read, except with --merge: then the inputs
# that reached new code are merged into it (for the record in docs/verification.md).
#   scripts/dev/fuzz.sh [SECONDS] [--merge]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-600} merge=${2:-}
build=build-fuzz
scripts/deps.sh >/dev/null
missing=()
for p in clang-16 libclang-rt-16-dev libomp-16-dev; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-16 -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DDRPACK_FUZZ=ON -DDRPACK_LAMMPS=OFF -DDRPACK_PYTHON=OFF -DDRPACK_BUILD_BENCH=OFF >/dev/null
readers=(case grading csv lammps yade vtp drpk)
ninja -C "$build" "${readers[@]/#/fuzz_}" >/dev/null
mkdir -p "$build/findings"
export OMP_NUM_THREADS=1 UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
run() {  # run READER: fuzzes it for the given seconds; prints its closing line
  local reader=$1 fresh="$build/corpus-$1"
  rm -rf "$fresh" && mkdir -p "$fresh"
  if "$build/tests/fuzz_$reader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$build/findings/$reader-" -print_final_stats=1 "$fresh" "tests/fuzz/corpus/$reader" \
    >"$build/fuzz-$reader.log" 2>&1; then
    local log="$build/fuzz-$reader.log" coverage execs
    coverage=$({ grep -o 'cov: [0-9]* ft: [0-9]*' "$log" || true; } | tail -n1)
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz $reader: ${seconds} s, $execs inputs, no finding (edges and features reached, $coverage)"
  else
    echo "fuzz $reader: FINDING (log: $build/fuzz-$reader.log)"
    grep -E "ERROR|SUMMARY|Test unit written" "$build/fuzz-$reader.log" | head -n 5
    return 1
  fi
  if [ "$merge" = --merge ]; then
    "$build/tests/fuzz_$reader" -merge=1 "tests/fuzz/corpus/$reader" "$fresh" >/dev/null 2>&1
  fi
}
if [ "${FUZZ_JOBS:-2}" = 1 ]; then  # one core, leaving the other to other work
  for reader in "${readers[@]}"; do run "$reader" || status=1; done
else
  for ((k = 0; k < ${#readers[@]}; k += 2)); do
    run "${readers[k]}" & first=$!
    if [ $((k + 1)) -lt ${#readers[@]} ]; then run "${readers[k + 1]}" || status=1; fi
    wait "$first" || status=1
  done
fi
exit $status
