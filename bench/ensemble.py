#!/usr/bin/python3
"""Same physics before and after a change, for the chaotic fills.

One damped point or shaken window of a bouncing fill moves by per cent under a 1e-13 m change of
one sphere, so two builds are compared by ensembles, not by single runs: for each binary,
  gas:     the peers' 64-sphere shaken bed (apps/cases/peers/shake_fill64.prm, 0.1 s), N starts
           with sphere 1 moved by k x 1e-13 m along x (k = 0..N-1): mean dissipated power;
  coupled: the 64-sphere damper on the lumped beam at 400mV, 37.5 Hz, a fixed 1 s of drive,
           N fills (particles/seed = 1..N): mean coupled tip amplitude;
printed as mean +- standard error with the difference in units of the combined error, and how
many of the N runs gave identical numbers (a change that keeps every bit gives N of N).

    bench/ensemble.py OLD/pdamp NEW/pdamp [--n 16] [--jobs 2]
Run from the repository root. About 4 minutes for N = 16 on 2 cores.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from sa import common  # noqa: E402  (the ensemble's start files and statistics, shared)

GAS_CASE = "apps/cases/peers/shake_fill64.prm"
GAS_START = "apps/cases/peers/data.fill64"
COUPLED_CASE = "apps/cases/olson2003/spheres64_400mV.prm"


def moved_start_file(k, directory):
    """data.fill64 with sphere 1 moved by k x 1e-13 m along x (scripts/sa/common.py)."""
    return common.moved_start_file(GAS_START, k, directory)


def run(command):
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


stats = common.mean_stderr


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--n", type=int, default=16, help="starts per ensemble")
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        starts = [moved_start_file(k, tmp) for k in range(args.n)]
        jobs = []
        for binary in (args.old, args.new):
            for start in starts:
                jobs.append(("gas", binary, [binary, "shake", GAS_CASE, "--set", f"particles/start_file={start}",
                                             "--json", "--quiet"]))
            for seed in range(1, args.n + 1):
                jobs.append(("coupled", binary, [binary, "run", COUPLED_CASE, "--set", "structure/model=lumped",
                                                 "--set", "drive/frequency=37.5", "--set", "time/min=1",
                                                 "--set", "time/max=1", "--set", f"particles/seed={seed}",
                                                 "--json", "--quiet"]))
        with ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(lambda j: run(j[2]), jobs))
    table = {}
    for (kind, binary, _), r in zip(jobs, results):
        value = r["power_w"] if kind == "gas" else r["tip_amplitude_m"]
        table.setdefault(kind, {}).setdefault(binary, []).append(value)
    for kind, label in (("gas", "gas 64, mean dissipated power [W]"),
                        ("coupled", "coupled 64, mean tip amplitude [m]")):
        old, new = table[kind][args.old], table[kind][args.new]
        (mo, so), (mn, sn) = stats(old), stats(new)
        same = sum(a == b for a, b in zip(old, new))
        print(f"{label}: old {mo:.6g} +- {so:.2g}, new {mn:.6g} +- {sn:.2g}, "
              f"difference {(mn - mo) / math.hypot(so, sn):+.2f} combined s.e.; identical runs {same}/{len(old)}")


if __name__ == "__main__":
    main()
