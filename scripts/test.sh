#!/usr/bin/env bash
# Builds and runs every test (unit, verification, regression) through CTest.
# Pass a label to run one tier: scripts/test.sh unit
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
label=()
[ $# -gt 0 ] && label=(-L "$1")
ctest --test-dir build --output-on-failure "${label[@]}"
