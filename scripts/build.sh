#!/usr/bin/env bash
# Configures and builds drpack (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
# The Python module is built for Debian's python3 (numpy, pytest from scripts/deps.sh), not for a
# pyenv shim that may come first on PATH.
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${python[@]}" >/dev/null
cmake --build build
