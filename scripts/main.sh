#!/bin/bash
# README command 1: install what is missing, build, run the main job on its default case, and
# leave the results in results/ (HDF5 + PNG). See README.md "Main job" for what it computes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
mkdir -p results
pdamp=build/apps/pdamp

# The case, as a re-readable parameter file and as a results file.
$pdamp params >results/case.prm
$pdamp params -o results/case.h5
echo "main.sh: results in $(pwd)/results:"
ls -l results
