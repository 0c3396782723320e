#!/bin/bash
# The characterize map through its plot script (apps/plot_characterize.py, h5py + matplotlib):
# a quick map of one sphere at three levels, the PNG written and one curve per start reported;
# then the slopes script on a map of known power laws, and the map comparison on it; the coupled
# points' fill loss against the quick map (scripts/fill_memory.py); then a prediction from the quick map drawn
# beside a sweep by apps/plot_sweep.py.
# Usage: characterize_plot.sh PDAMP SOURCE_DIR SCRATCH
set -euo pipefail
pdamp=$1 source=$2 scratch=$3
mkdir -p "$scratch"
"$pdamp" characterize --set particles/count=1 --set particles/diameter=6.35e-3 --set time/settle=0.02 \
  --set characterize/gamma=0.5,2,4 --set characterize/ring_in=2 --set characterize/cycles=8 --quiet \
  -o "$scratch/map.h5" > /dev/null
out=$(/usr/bin/python3 "$source/apps/plot_characterize.py" "$scratch/map.h5=one sphere" -o "$scratch/map.png")
echo "$out"
[ "$(echo "$out" | grep -c ': 3 cells$')" = 2 ] || { echo "expected two curves of 3 cells"; exit 1; }
head -c 8 "$scratch/map.png" | od -An -c | grep -q 'P   N   G' || { echo "not a PNG"; exit 1; }

# The slopes script (apps/characterize_slopes.py) on a map written here with known power laws,
# Re M* = 2 Gamma^-2, -Im M* = 3 Gamma^-1, |M*| from them, power 1e-3 Gamma, each with 1 % errors
# and exact values: the fitted exponents are the laws' to rounding, and Re M* where it is
# not resolved (a cell of 0 +- 0.01) is left out.
/usr/bin/python3 - "$scratch/laws.h5" <<'PY'
import sys, h5py, numpy as np
g = np.array([5.0, 6, 8, 10, 14, 20])
re, im, p = 2 * g**-2, -3 * g**-1, 1e-3 * g
re[-1] = 0.0
with h5py.File(sys.argv[1], "w") as f:
    c = f.create_group("characterize")
    for k, v in {"gamma": g, "frequency": np.full(6, 240.0), "thrown": np.zeros(6),
                 "apparent_mass_re": re, "apparent_mass_re_stderr": np.maximum(0.01 * re, 0.01 * 2 * 20.0**-2),
                 "apparent_mass_im": im, "apparent_mass_im_stderr": 0.01 * -im,
                 "power": p, "power_stderr": 0.01 * p}.items():
        c[k] = v
PY
fits=$(/usr/bin/python3 "$source/apps/characterize_slopes.py" "$scratch/laws.h5" --gamma 5:20)
echo "$fits"
echo "$fits" | grep -q 're_apparent_mass *-2.000 +- .* (5 of 6 cells' || { echo "Re M* slope not -2 on 5 cells"; exit 1; }
echo "$fits" | grep -q 'minus_im_apparent_mass *-1.000 +- .* (6 of 6 cells' || { echo "-Im M* slope not -1"; exit 1; }
echo "$fits" | grep -q 'power *+1.000 +- ' || { echo "power slope not +1"; exit 1; }

# The map comparison (apps/compare_maps.py) of the laws' map against a copy with one cell's
# Re M* moved by 3 of its standard errors (each map's 1 %, combined 1.41 %: z = 3 / sqrt 2)
# and one cell more: that cell's z and relative change, the others 0, the extra cell unmatched.
/usr/bin/python3 - "$scratch/laws.h5" "$scratch/moved.h5" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "w") as b:
    c = b.create_group("characterize")
    for k in a["characterize"]:
        v = np.array(a["characterize"][k])
        c[k] = np.append(v, v[-1] if k != "gamma" else 30.0)
    re = np.array(c["apparent_mass_re"]); re[2] += 3 * c["apparent_mass_re_stderr"][2]
    c["apparent_mass_re"][...] = re
PY
compared=$(/usr/bin/python3 "$source/apps/compare_maps.py" "$scratch/laws.h5" "$scratch/moved.h5")
echo "$compared"
echo "$compared" | grep -q '^  8.000 .* +2.1 *+0.0 ' || { echo "the moved cell's z is not 3 / sqrt 2"; exit 1; }
echo "$compared" | grep -q '^6 cells (1 in one map only): largest |z| 2.1' || { echo "summary wrong"; exit 1; }

# The coupled points' fill loss against the map (scripts/fill_memory.py): a sweep file written
# here with one point bouncing at Gamma 0.6, 38 Hz, whose dissipation per cycle is that of
# -Im M*/m = 0.3 for the quick map's sphere (E = 0.3 pi w^2 A^2 m), and one riding along.
/usr/bin/python3 - "$scratch/map.h5" "$scratch/bouncing.h5" <<'PY'
import sys, math, h5py, numpy as np
m = float(h5py.File(sys.argv[1], "r")["characterize/fill_mass"][0])
w = 2 * math.pi * 38.0
a = np.array([0.6, 0.3]) * 9.80665 / w**2
with h5py.File(sys.argv[2], "w") as f:
    g = f.create_group("sweep")
    g["frequency"], g["tip_amplitude"], g["regime"] = np.full(2, 38.0), a, np.array([2, 1])
    g["dissipated_per_cycle_normal"] = np.array([0.2, 0.0]) * math.pi * w**2 * a**2 * m
    g["dissipated_per_cycle_friction_pp"] = np.zeros(2)
    g["dissipated_per_cycle_friction_pw"] = np.array([0.1, 0.0]) * math.pi * w**2 * a**2 * m
PY
memory=$(/usr/bin/python3 "$source/scripts/fill_memory.py" --map "$scratch/map.h5" "$scratch/bouncing.h5=written" \
  -o "$scratch/memory.png")
echo "$memory"
echo "$memory" | grep -q '^written: 2 points in .* 1 bouncing below Gamma 1$' || { echo "points not counted"; exit 1; }
echo "$memory" | grep -q '38.0000 Hz: Gamma 0.600, -Im M\*/m 0.3000 (settled map there ' || { echo "loss not 0.3"; exit 1; }
head -c 8 "$scratch/memory.png" | od -An -c | grep -q 'P   N   G' || { echo "memory plot not a PNG"; exit 1; }

# `pdamp predict` from the quick map, in the sweep file's layout, drawn with a structure-only
# sweep on one figure: plot_sweep.py tells the prediction from the sweep and reads both curves.
"$pdamp" predict --set particles/count=1 --set particles/diameter=6.35e-3 --set structure/model=lumped \
  --set sweep/frequencies=37:38:0.25 --fill-map "$scratch/map.h5" --quiet -o "$scratch/predicted.h5" > /dev/null
"$pdamp" sweep --set particles/count=0 --set structure/model=lumped --set sweep/frequencies=37:38:0.25 \
  --set sweep/refine_rounds=0 --set time/min=0.5 --set time/max=0.5 --quiet -o "$scratch/sweep.h5" > /dev/null
/usr/bin/python3 "$source/apps/plot_sweep.py" "$scratch/sweep.h5=undamped" "$scratch/predicted.h5=one sphere" \
  -o "$scratch/predicted.png"
head -c 8 "$scratch/predicted.png" | od -An -c | grep -q 'P   N   G' || { echo "prediction plot not a PNG"; exit 1; }
/usr/bin/python3 - "$source/apps" "$scratch/predicted.h5" "$scratch/sweep.h5" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import plot_sweep
predicted, swept = plot_sweep.read_sweep(sys.argv[2]), plot_sweep.read_sweep(sys.argv[3])
assert plot_sweep.is_prediction(predicted) and not plot_sweep.is_prediction(swept)
names = [c[0] for c in plot_sweep.curves(predicted)]
assert names == [" (increasing)", " (decreasing)"], names
assert all(len(c[1]) == 5 for c in plot_sweep.curves(predicted)), "5 frequencies per branch"
print("prediction read as a sweep:", names)
PY
