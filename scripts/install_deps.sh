#!/bin/bash
# Install what pdamp needs from Debian 12 packages, and nothing that is already there.
# Idempotent: a second run installs nothing. As root it uses apt-get; as another user it prints
# the apt-get line to run and stops (exit 1).
#   scripts/install_deps.sh            build, test and plot dependencies
#   scripts/install_deps.sh --peers    also the LAMMPS peer for `pdamp bench`
set -euo pipefail

packages=(
  cmake g++ make git pkg-config
  libdeal.ii-dev      # brings PETSc, SLEPc, OpenMPI and parallel HDF5: the only HDF5 pdamp uses
  openmpi-bin         # mpirun, for parallel sweeps
  libeigen3-dev libgtest-dev libcli11-dev
  python3-matplotlib python3-h5py
)
if [[ "${1:-}" == "--peers" ]]; then
  packages+=(lammps)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "install_deps: missing packages; as root, run:" >&2
  echo "  apt-get update && $line" >&2
  exit 1
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends ${missing[*]}
