#!/usr/bin/env bash
# drpack installed as a tool and used from the installed tree alone, in a temporary folder:
#   - `cmake --install build --prefix P`, P a virtual environment: P/bin/drpack --version and the
#     whole pipeline of a tiny case (tests/install/tiny.toml) on the installed grading;
#   - find_package(drpack) from a project outside the tree (tests/install/consumer);
#   - `import drpack` with P's Python, then from a second environment made by `pip install .`
#     (offline, Debian's setuptools: --no-build-isolation), neither with PYTHONPATH;
#   - a configure that cannot find the optional parts (LAMMPS, pybind11) says which it leaves out
#     and succeeds.
#   scripts/dev/install_check.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
scripts/build.sh >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
/usr/bin/python3 -m venv --system-site-packages "$prefix"  # numpy from Debian
cmake --install build --prefix "$prefix" >/dev/null
cd "$work"
unset PYTHONPATH

"$prefix/bin/drpack" --version
sed "s|GRADING|$prefix/share/drpack/data/grading-U153.csv|" "$src/tests/install/tiny.toml" >tiny.toml
"$prefix/bin/drpack" run tiny.toml -o run --threads 2 >run.log 2>&1 || { tail -n 20 run.log; exit 1; }
test -s run/summary.json && test -s run/target/state.drpk
echo "installed drpack: the tiny case ran ($(grep -c . run.log) log lines)"

cmake -S "$src/tests/install/consumer" -B consumer -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build consumer >/dev/null
./consumer/consumer tiny.toml

check_module() {  # check_module PYTHON: imports drpack from PYTHON's environment and measures the run
  "$1" - <<PY
import drpack, sys
assert drpack.__file__.startswith(sys.prefix), drpack.__file__
case = drpack.Case.from_toml("tiny.toml")
n = drpack.read_specimen("run/target/state.drpk").analyze(case.analysis).core_porosity
print(f"import drpack {drpack.__version__} (commit {drpack.__commit__}) from {drpack.__file__}: core porosity {n:.4f}")
PY
}
check_module "$prefix/bin/python"
/usr/bin/python3 -m venv --system-site-packages pip-env
(cd "$src" && "$work/pip-env/bin/pip" install --quiet --no-build-isolation --no-index .)
check_module "$work/pip-env/bin/python"
cmake -S "$src" -B without-optional -G Ninja -DCMAKE_DISABLE_FIND_PACKAGE_LAMMPSLibrary=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON >configure.log 2>&1 || { cat configure.log; exit 1; }
grep -q "without its LAMMPS engine" configure.log && grep -q "without its Python module" configure.log ||
  { echo "configure did not say which optional parts it left out"; cat configure.log; exit 1; }
echo "configure without LAMMPS and pybind11: succeeded, saying which parts it leaves out"
echo "install check passed"
