#!/bin/bash
# README command 1: install what is missing, build, run the main job on its default case, and
# leave the results in results/ (HDF5 + PNG). See README.md "Main job" for what it computes.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh pdamp
mkdir -p results
pdamp=build/apps/pdamp

# The case (the paper's scene, docs/design.md section 1) as a re-readable parameter file.
$pdamp params >results/case.prm

# The structure: modes of the Euler-Bernoulli beam with the empty cavity.
$pdamp modes apps/cases/beam/empty_cavity.prm -o results/modes.h5

# The main job: a reduced Olson (2003) validation on the lumped model at the 200mV level, the
# undamped and added-mass beams and the 1- and 64-sphere dampers swept through the first
# resonance (the paper's Figs. 4 and 5, fewer points and shorter runs than the full set of
# scripts/validate_olson2003.py). Sweeps in results/olson2003/lumped/*.h5, figures
# results/olson2003/fig4_lumped.png and fig5_lumped.png, table results/olson2003/table.md.
# The step is the one that bounds each curve's tip amplitude to time/accuracy (time/dt = auto,
# docs/speed-accuracy/README.md part g); the fill is rigid where it cannot move
# (particles/model = auto, the cases' default).
scripts/validate_olson2003.py --profile quick --models lumped --levels 200mV \
  --cases undamped,added_mass,one_sphere,spheres64 --set time/dt=auto --pdamp "$pdamp" --out results/olson2003

# The damper alone: one 1.59 mm sphere dropped on the cavity floor at 0.2 m/s (Olson's law),
# and the default fill (64 x 1.59 mm) shaken at 5 g, 40 Hz for 0.1 s. Both at the step that
# bounds their answer to time/accuracy (time/dt = auto): the impact's energy lost, and the gas's
# power, which moves by up to 6 % at the paper's 0.5 us (docs/speed-accuracy/README.md, part b).
$pdamp impact --set time/dt=auto -o results/impact.h5
$pdamp shake --set time/dt=auto -o results/shake.h5
apps/plot_results.py results/shake.h5 --x series/time --y series/work_walls --y series/dissipated_normal \
  --y series/dissipated_friction_pp --y series/dissipated_friction_pw -o results/shake_energy.png

echo "main.sh: results in $(pwd)/results (figures results/olson2003/*.png, table results/olson2003/table.md):"
ls -l results results/olson2003
