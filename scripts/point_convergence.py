#!/usr/bin/python3
"""Stopping-rule check of the point runner (issue: trustworthy frequency points).

For each case and frequency, runs `pdamp run --json` twice: with the case's own stopping rule
(time/min, time/max, steady/tolerance) and with a fixed 30 s of drive (time/min = time/max =
30), and prints both amplitudes with their standard errors, the difference, and whether the
default run is within max(2 %, 2 standard errors) of the long one.

    scripts/point_convergence.py [--pdamp build/apps/pdamp] [--cases one_sphere_200mV,spheres64_200mV]
                                 [--frequencies 36.0,37.3,37.7] [--long 30] [--jobs 2] [--out FILE.json]
"""
import argparse
import concurrent.futures
import json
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
    ap.add_argument("--cases", default="one_sphere_200mV,spheres64_200mV")
    ap.add_argument("--frequencies", default="36.0,37.3,37.7")
    ap.add_argument("--long", type=float, default=30.0, help="drive time of the reference runs [s]")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    jobs = []
    for case in a.cases.split(","):
        for f in [float(x) for x in a.frequencies.split(",")]:
            jobs.append((case, f, []))
            jobs.append((case, f, ["--set", "time/min=%g" % a.long, "--set", "time/max=%g" % a.long]))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda j: run(a.pdamp, *j), jobs))
    rows, ok_all = [], True
    print("case                 f [Hz]   default [m]            t [s]  wall [s]   %gs [m]                 diff    ok" % a.long)
    for k in range(0, len(jobs), 2):
        case, f, _ = jobs[k]
        d, l = results[k], results[k + 1]
        diff = d["tip_amplitude_m"] / l["tip_amplitude_m"] - 1.0
        bound = max(0.02, 2.0 * d["tip_amplitude_stderr_m"] / d["tip_amplitude_m"])
        ok = abs(diff) <= bound
        ok_all = ok_all and ok
        print("%-20s %6.2f   %.4e +- %.1e  %6.2f  %7.1f   %.4e +- %.1e  %+6.2f%%  %s" % (
            case, f, d["tip_amplitude_m"], d["tip_amplitude_stderr_m"], d["simulated_time_s"], d["wall_time_s"],
            l["tip_amplitude_m"], l["tip_amplitude_stderr_m"], 100 * diff, "yes" if ok else "NO"))
        rows.append({"case": case, "frequency_hz": f, "default": d, "long": l, "relative_difference": diff,
                     "bound": bound, "ok": ok})
    if a.out:
        with open(a.out, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())
