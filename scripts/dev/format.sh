#!/usr/bin/env bash
# Formats drpack's C++ with .clang-format; --check only reports (the `format` CTest test).
#   scripts/dev/format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/../.."
files=$(git ls-files 'src/*.cpp' 'src/*.hpp' 'app/*.cpp' 'app/*.hpp' 'tests/*.cpp' 'tests/*.hpp' \
        'bench/*.cpp' 'bench/*.hpp' 'scripts/*.cpp')
if [ "${1:-}" = "--check" ]; then
  clang-format --dry-run --Werror $files
  echo "format: $(echo "$files" | wc -l) files as .clang-format says"
else
  clang-format -i $files
fi
