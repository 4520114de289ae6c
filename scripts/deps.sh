#!/usr/bin/env bash
# Installs the Debian packages drpack builds and runs with, when some are missing.
set -euo pipefail
packages=(cmake ninja-build g++ libgtest-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev
          libspdlog-dev libfmt-dev libeigen3-dev nlohmann-json3-dev gnuplot-nox povray clang-format
          pybind11-dev python3-dev python3-numpy python3-pytest
          python3-venv python3-setuptools python3-wheel  # `pip install .`
          git)  # the build records its commit; scripts/dev/format.sh lists the tracked files
# The LAMMPS engine's (engine.backend = "lammps"): the library, MPI's headers and mpirun. Without
# their recommends, which pull in LAMMPS's documentation.
lammps_packages=(liblammps-dev mpi-default-dev mpi-default-bin)
# Installs those of the given packages that are missing; apt-get options first.
install_missing() {
  local options=() missing=()
  while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do options+=("$1"); shift; done
  for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${options[@]}" "${missing[@]}"
}
install_missing "${packages[@]}"
install_missing --no-install-recommends "${lammps_packages[@]}" ||
  echo "LAMMPS's library was not installed: drpack builds without its LAMMPS engine"
