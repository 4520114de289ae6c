#!/usr/bin/env bash
# Builds and runs every test (unit, verification, regression) through CTest.
# Pass a label to run one tier: scripts/test.sh unit
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [ $# -gt 0 ]; then
  ctest --test-dir build --output-on-failure -L "$1"
else
  # The quick case's pipeline runs beside the rest, which is mostly one-thread tests in folders of
  # their own; it shares no folder with them. Serial, CTest took 763 s, 398 of them that one test;
  # side by side 681 s (the quick test 681 s, the rest 668 s; the 2-core VM, at f07e49f).
  quick_log=$(mktemp)
  ctest --test-dir build --output-on-failure -R '^QuickPipeline[.]' >"$quick_log" 2>&1 &
  quick=$!
  rest=0
  ctest --test-dir build --output-on-failure -E '^QuickPipeline[.]' || rest=$?
  quick_status=0
  wait "$quick" || quick_status=$?
  cat "$quick_log"
  rm -f "$quick_log"
  [ "$rest" -eq 0 ] && [ "$quick_status" -eq 0 ] || exit 1
fi
# The Python module's tests, where the build made the module: with the Python it was built for
# when that one has numpy and pytest (a pyenv shim may shadow Debian's), else the system's.
if compgen -G "build/python/drpack*.so" >/dev/null; then
  built_for=$(sed -n 's/^Python3_EXECUTABLE:[^=]*=//p' build/CMakeCache.txt)
  for py in "$built_for" /usr/bin/python3; do
    if [ -x "$py" ] && "$py" -c "import numpy, pytest" 2>/dev/null; then
      PYTHONPATH="$PWD/build/python" "$py" -m pytest -q tests/python
      exit
    fi
  done
  echo "python tests: no Python with numpy and pytest (scripts/deps.sh installs them)" >&2
  exit 1
fi
