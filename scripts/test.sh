#!/usr/bin/env bash
# Builds and runs every test (unit, verification, regression) through CTest.
# Pass a label to run one tier: scripts/test.sh unit (or long: the shipped quick case end to end)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [ $# -gt 0 ]; then
  ctest --test-dir build --output-on-failure -j2 -L "$1"
else
  # Two tests at a time, each on one thread unless tests/CMakeLists.txt gives it both cores; the
  # `long` label (the shipped quick case, about 2 minutes) is left out: scripts/test.sh long.
  ctest --test-dir build --output-on-failure -j2 -LE long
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
