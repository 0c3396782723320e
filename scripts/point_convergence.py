#!/usr/bin/python3
"""Coverage of a frequency point's error bar on repeated real points (fem/steady_state.h).

For each case, frequency and seed (particles/seed: another random fill, settled anew), runs
`pdamp run --json` twice: with the case's own stopping rule, and with a fixed long drive
(time/min = time/max = --long) whose averaging window is that long run's own truth. It prints
both amplitudes with their standard errors and whether the default run's +-2 standard errors
cover the long run's amplitude (the long run's own error added in quadrature), then the count.

    scripts/point_convergence.py [--pdamp build/apps/pdamp] [--cases spheres64_400mV]
                                 [--frequencies 37.54] [--seeds 1,2,3] [--long 40] [--jobs 2]
                                 [--set KEY=VALUE ...] [--out FILE.json]

Different seeds are different fills: their long-run amplitudes differ by more than one run's
error (docs/point_convergence/README.md), so each default run is compared with the long run of
its own seed.
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run(pdamp, case, frequency, extra):
    cmd = [pdamp, "run", "--json", "--quiet", os.path.join(ROOT, "apps", "cases", "olson2003", case + ".prm"),
           "--set", "drive/frequency=%g" % frequency] + extra
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    ap.add_argument("--cases", default="spheres64_400mV")
    ap.add_argument("--frequencies", default="37.54")
    ap.add_argument("--seeds", default="1", help="comma-separated particles/seed values")
    ap.add_argument("--long", type=float, default=40.0, help="drive time of the reference runs [s]")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="extra setting for every run")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    common = []
    for kv in a.set:
        common += ["--set", kv]
    jobs = []
    for case in a.cases.split(","):
        for f in [float(x) for x in a.frequencies.split(",")]:
            for seed in a.seeds.split(","):
                extra = common + ["--set", "particles/seed=" + seed]
                jobs.append((case, f, seed, extra))
                jobs.append((case, f, seed, extra + ["--set", "time/min=%g" % a.long, "--set", "time/max=%g" % a.long]))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda j: run(a.pdamp, j[0], j[1], j[3]), jobs))
    rows, covered = [], 0
    print("case                 f [Hz]  seed  default [m]            t [s]  wall [s]   %gs [m]                 diff     covered" % a.long)
    for k in range(0, len(jobs), 2):
        case, f, seed, _ = jobs[k]
        d, l = results[k], results[k + 1]
        diff = d["tip_amplitude_m"] - l["tip_amplitude_m"]
        ok = abs(diff) <= 2.0 * math.hypot(d["tip_amplitude_stderr_m"], l["tip_amplitude_stderr_m"])
        covered += ok
        print("%-20s %6.2f  %4s  %.5e +- %.1e  %6.2f  %7.1f   %.5e +- %.1e  %+6.3f%%  %s" % (
            case, f, seed, d["tip_amplitude_m"], d["tip_amplitude_stderr_m"], d["simulated_time_s"], d["wall_time_s"],
            l["tip_amplitude_m"], l["tip_amplitude_stderr_m"], 100 * diff / l["tip_amplitude_m"], "yes" if ok else "NO"))
        rows.append({"case": case, "frequency_hz": f, "seed": seed, "default": d, "long": l, "covered": ok})
    print("covered: %d of %d" % (covered, len(rows)))
    if a.out:
        with open(a.out, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
