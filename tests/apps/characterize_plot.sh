#!/bin/bash
# The characterize map through its plot script (apps/plot_characterize.py, h5py + matplotlib):
# a quick map of one sphere at three levels, the PNG written and one curve per start reported.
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
