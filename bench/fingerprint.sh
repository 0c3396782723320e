#!/bin/bash
# Numerical fingerprint of a pdamp binary: the --json summaries of a fixed set of short impact,
# shake and run commands (every structure model, both contact laws), with the timing fields
# removed. Two builds that must give the same numbers (a refactoring) give the same file:
#   bench/fingerprint.sh OLD/pdamp > old.txt; bench/fingerprint.sh NEW/pdamp > new.txt
#   diff old.txt new.txt
# Run from the repository root (the peers' case reads its start file by a relative path).
# About 2 minutes on one core, most of it the full solid.
set -euo pipefail
pdamp=${1:?usage: bench/fingerprint.sh PATH/TO/pdamp}
strip_timing() {
  python3 -c '
import json, sys
d = json.load(sys.stdin)
for k in ("wall_time_s", "us_per_step", "assembly_time_s", "solve_time_s"):
    d.pop(k, None)
print(json.dumps(d, sort_keys=True))'
}
one() {
  local name=$1; shift
  printf '%s: ' "$name"
  "$pdamp" "$@" --json --quiet | strip_timing
}
short="--set time/settle=0.01 --set time/min=0.05 --set time/max=0.05 --set drive/frequency=37.6"
c64=apps/cases/olson2003/spheres64_400mV.prm
one impact_wall_olson impact
one impact_wall_olson_exact impact --set material/olson_increment=exact --set impact/speed=0.1
one impact_sphere_hm_oblique impact --set impact/target=sphere --set material/contact_law=hertz-mindlin \
    --set impact/angle_deg=30 --set impact/spin=20
one impact_wall_pair_oblique impact --set material/wall_stiffness=pair --set impact/angle_deg=45
one shake_fill64_olson shake apps/cases/olson2003/fill64.prm --set shake/duration=0.03 --set shake/window=0.03
one shake_peers64_hm shake apps/cases/peers/shake_fill64.prm --set shake/duration=0.03 --set shake/window=0.03
one shake_fill64_dt_auto shake apps/cases/olson2003/fill64.prm --set time/dt=auto --set shake/duration=0.01 --set shake/window=0.01
one shake_peers512_dense_olson shake apps/cases/peers/shake_fill512.prm --set material/contact_law=olson --set time/settle=0.03 \
    --set shake/amplitude=1e-9 --set shake/duration=0.01 --set shake/window=0.01
one shake_peers512_dense_hm shake apps/cases/peers/shake_fill512.prm --set time/settle=0.03 \
    --set shake/amplitude=1e-9 --set shake/duration=0.01 --set shake/window=0.01
one run_lumped run $c64 $short --set structure/model=lumped
one run_lumped_dt_auto run $c64 $short --set structure/model=lumped --set time/dt=auto
one run_lumped_1sphere run apps/cases/olson2003/one_sphere_400mV.prm $short --set structure/model=lumped
one run_eb run $c64 $short --set structure/model=eb
one run_eb_modal run $c64 $short --set structure/model=eb-modal --set structure/modes=4
one run_solid_modal run $c64 $short --set structure/model=solid-modal --set structure/modes=4
one run_added_mass run apps/cases/olson2003/added_mass_400mV.prm $short --set structure/model=eb-modal
one run_solid run apps/cases/olson2003/undamped_400mV.prm --set structure/model=solid \
    --set time/dt=1e-7 --set time/settle=0 --set time/min=0.003 --set time/max=0.003 \
    --set drive/frequency=37.6
one run_solid_spheres run $c64 --set structure/model=solid \
    --set time/dt=1e-7 --set time/settle=0.01 --set time/min=0.002 --set time/max=0.002 \
    --set drive/frequency=37.6
