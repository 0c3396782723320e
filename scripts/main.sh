#!/bin/bash
# README command 1: install what is missing, build, run the main job on its default case, and
# leave the results in results/ (HDF5 + PNG). See README.md "Main job" for what it computes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh pdamp
mkdir -p results
pdamp=build/apps/pdamp
plot=apps/plot_results.py

# The case (the paper's scene, DESIGN section 1) as a re-readable parameter file.
$pdamp params >results/case.prm

# The structure: modes of the Euler-Bernoulli beam with the empty cavity, and its steady
# response at the first resonance under the 200mV drive (0.2 mm by calibration).
$pdamp modes apps/cases/beam/empty_cavity.prm -o results/modes.h5
$pdamp run --set particles/count=0 --set drive/frequency=38.0557 --set time/min=20 --set time/max=25 -o results/run_structure.h5

# The damper: one 1.59 mm sphere dropped on the cavity floor at 0.2 m/s (Olson's law), then the
# default fill (64 x 1.59 mm) settled in the cavity and shaken at 5 g, 40 Hz for 0.1 s.
$pdamp impact -o results/impact.h5
$pdamp shake -o results/shake.h5
$plot results/shake.h5 --x series/time --y series/wall_force_z -o results/shake_wall_force.png
$plot results/shake.h5 --x series/time --y series/work_walls --y series/dissipated_normal \
  --y series/dissipated_friction_pp --y series/dissipated_friction_pw -o results/shake_energy.png

echo "main.sh: results in $(pwd)/results (open results/shake.xdmf in ParaView for the spheres):"
ls -l results
