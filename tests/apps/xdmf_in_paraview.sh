#!/bin/bash
# The XDMF files of `shake -o` and `run -o` as ParaView 5.11 reads them (ctest -L long, where
# pvbatch is installed): both Xdmf3 readers make 64 vertex cells of the 64 spheres and the
# cavity's 12 edges over its 8 corners, and the beam's 20 segments; Xdmf3ReaderT names the
# blocks (beam[k], particles[k], cavity[k]). Xdmf3ReaderS reads every grid as a piece of one
# dataset, without names, by design (docs/reference/export.md): the files with one object each
# (shake_particles.xdmf, run_beam.xdmf, ...) give it one dataset per file, named by the file.
#   tests/apps/xdmf_in_paraview.sh PDAMP PVBATCH OUTDIR
set -euo pipefail
pdamp=$1 pvbatch=$2 out=$3
here=$(cd "$(dirname "$0")" && pwd)
cases=$here/../../apps/cases
rm -rf "$out" && mkdir -p "$out" && cd "$out"
"$pdamp" shake "$cases/peers/shake_fill64.prm" --set time/settle=0.005 --set shake/duration=0.01 \
  --set shake/window=0.01 --set shake/snapshot_interval=2e-3 -q -o shake.h5
"$pdamp" run "$cases/olson2003/spheres64_400mV.prm" --set structure/model=eb --set time/settle=0.01 \
  --set time/settle_max=0.01 --set time/min=0.2 --set time/max=0.2 --set drive/frequency=37.5 \
  --snapshot-cycles 1 -q -o run.h5 2>/dev/null
"$pvbatch" "$here/pvbatch_counts.py" shake.xdmf 2>/dev/null | grep '^Xdmf3Reader' > shake.txt
"$pvbatch" "$here/pvbatch_counts.py" run.xdmf 2>/dev/null | grep '^Xdmf3Reader' > run.txt
cat > shake.expected <<'END'
Xdmf3ReaderS - points 64 cells 64
Xdmf3ReaderS - points 8 cells 12
Xdmf3ReaderT particles[7] points 64 cells 64
Xdmf3ReaderT cavity[7] points 8 cells 12
END
cat > run.expected <<'END'
Xdmf3ReaderS - points 21 cells 20
Xdmf3ReaderS - points 64 cells 64
Xdmf3ReaderS - points 8 cells 12
Xdmf3ReaderT beam[19] points 21 cells 20
Xdmf3ReaderT particles[19] points 64 cells 64
Xdmf3ReaderT cavity[19] points 8 cells 12
END
for object in particles cavity; do
  "$pvbatch" "$here/pvbatch_counts.py" shake_$object.xdmf 2>/dev/null | grep '^Xdmf3Reader' >> shake_objects.txt
done
for object in beam particles cavity; do
  "$pvbatch" "$here/pvbatch_counts.py" run_$object.xdmf 2>/dev/null | grep '^Xdmf3Reader' >> run_objects.txt
done
cat > shake_objects.expected <<'END'
Xdmf3ReaderS - points 64 cells 64
Xdmf3ReaderT - points 64 cells 64
Xdmf3ReaderS - points 8 cells 12
Xdmf3ReaderT - points 8 cells 12
END
cat > run_objects.expected <<'END'
Xdmf3ReaderS - points 21 cells 20
Xdmf3ReaderT - points 21 cells 20
Xdmf3ReaderS - points 64 cells 64
Xdmf3ReaderT - points 64 cells 64
Xdmf3ReaderS - points 8 cells 12
Xdmf3ReaderT - points 8 cells 12
END
diff shake.expected shake.txt && diff run.expected run.txt && diff shake_objects.expected shake_objects.txt &&
  diff run_objects.expected run_objects.txt && echo "xdmf_in_paraview: ok"
