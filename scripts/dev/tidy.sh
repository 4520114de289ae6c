#!/usr/bin/env bash
# clang-tidy over the library with .clang-tidy's checks, two files at a time; fails on a warning.
#   scripts/dev/tidy.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
scripts/deps.sh
dpkg -s clang-tidy >/dev/null 2>&1 || { sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo";
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq clang-tidy; }
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
log=$(mktemp)
git ls-files 'src/*.cpp' | xargs -P 2 -n 4 clang-tidy -p "$build" --quiet >"$log" 2>&1 || true
warnings=$(grep -c "warning:" "$log" || true)
grep "warning:" "$log" | sort -u || true
echo "clang-tidy: $warnings warnings (log: $log)"
[ "$warnings" -eq 0 ]
