#!/usr/bin/python3
"""How long a step check's runs must be: the paired difference half - full step against the
runs' length.

    scripts/check_run_length.py --out DIR [--case spheres64_400mV] [--frequency 37.525]
        [--dt 4.98529036e-7] [--length 15] [--fills 3] [--jobs 2] [--pdamp PDAMP] [--no-run]

Runs the step check's ensemble at one point by hand (coupling/step_check.h: the steady start,
particles/seed 1, 2, 3, each at dt and dt / 2) for --length seconds each with the time series
written (`pdamp run -o`), then cuts every series at T = 2 ... length s and estimates the tip
amplitude of each cut the way a point stopped at time/max = T does (fem/steady_state.h: the
first quarter of the cycles dropped as warm-up, one first-harmonic fit over the rest, cut to
whole batches of 10 cycles). Per T: the paired difference (mean over the fills
of A(dt/2) - A(dt)) with the standard error of its spread (sample standard deviation / sqrt
fills), and its distance from the full length's. Writes DIR/run_length.md and
DIR/run_length.png; the runs' files stay in DIR (--no-run redoes the table from them).
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run_file(out, fill, half):
    return os.path.join(out, "fill%d_%s.h5" % (fill, "half" if half else "full"))


def run_one(args, fill, half):
    dt = args.dt * (0.5 if half else 1.0)
    cmd = [args.pdamp, "run", os.path.join(ROOT, "apps", "cases", "olson2003", args.case + ".prm"),
           "--quiet", "--snapshot-cycles", "0", "-o", run_file(args.out, fill, half),
           "--set", "structure/model=lumped", "--set", "particles/model=dem",
           "--set", "drive/frequency=%g" % args.frequency, "--set", "time/start=steady",
           "--set", "time/dt=%.9g" % dt, "--set", "time/min=%g" % args.length,
           "--set", "time/max=%g" % args.length, "--set", "particles/seed=%d" % (1 + fill)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return " ".join(cmd)


def cycle_phasors(path, frequency):
    """Each whole drive cycle's first-harmonic phasor of the tip displacement [m]."""
    with h5py.File(path, "r") as f:
        t = f["series/time"][:]
        x = f["series/tip_displacement"][:]
    period = 1.0 / frequency
    k = np.floor((t - t[0]) / period).astype(int)
    phasors = []
    for c in range(k.max()):  # the last cycle may be cut
        m = k == c
        w = 2.0 * np.pi * frequency * t[m]
        basis = np.column_stack([np.cos(w), np.sin(w), np.ones_like(w)])
        a, b, _ = np.linalg.lstsq(basis, x[m], rcond=None)[0]
        phasors.append(complex(a, -b))
    return np.array(phasors)


def amplitude_at(p, n_cycles, batch_cycles=10):
    """The amplitude a point stopped after n_cycles cycles reports (fem/steady_state.h): the
    first quarter dropped, the window whole batches of batch_cycles ending at the last cycle,
    one first-harmonic fit over it (over whole cycles, the mean of the cycles' phasors)."""
    keep = (n_cycles - n_cycles // 4) // batch_cycles * batch_cycles
    return float(abs(np.mean(p[n_cycles - keep:n_cycles])))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--case", default="spheres64_400mV")
    ap.add_argument("--frequency", type=float, default=37.525)
    ap.add_argument("--dt", type=float, default=4.98529036e-7, help="the full step [s] (the sweep's auto step)")
    ap.add_argument("--length", type=float, default=15.0)
    ap.add_argument("--fills", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    ap.add_argument("--no-run", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    runs = [(fill, half) for fill in range(args.fills) for half in (True, False)]
    commands = []
    if not args.no_run:
        with ThreadPoolExecutor(args.jobs) as pool:
            commands = list(pool.map(lambda r: run_one(args, *r), runs))

    phasors = {r: cycle_phasors(run_file(args.out, *r), args.frequency) for r in runs}
    n_max = min(len(p) for p in phasors.values())
    lengths = [T for T in np.arange(2.0, args.length + 1e-9, 1.0)]
    rows = []
    for T in lengths:
        n = min(n_max, int(round(T * args.frequency)))
        full = np.array([amplitude_at(phasors[(i, False)], n) for i in range(args.fills)])
        half = np.array([amplitude_at(phasors[(i, True)], n) for i in range(args.fills)])
        d = half - full
        rows.append((T, np.mean(full), np.mean(d), np.std(d, ddof=1) / np.sqrt(args.fills), d))
    d_end = rows[-1][2]

    lines = ["# Step check: the paired difference against the runs' length", "",
             "%s at %g Hz, lumped, steady start, %d fills (particles/seed 1..%d), dt = %.4g us and "
             "half; each run %g s, cut at T (scripts/check_run_length.py)." % (
                 args.case, args.frequency, args.fills, args.fills, args.dt * 1e6, args.length), "",
             "| T [s] | mean A(dt) [mm] | half - full [%] | +- s.e. [%] | per fill [%] | "
             + "minus the %g s value [%%] |" % args.length,
             "|---|---|---|---|---|---|"]
    for T, a, d, se, per in rows:
        lines.append("| %g | %.5f | %+.3f | %.3f | %s | %+.3f |" % (
            T, a * 1e3, 100 * d / a, 100 * se / a, ", ".join("%+.2f" % (100 * x / a) for x in per),
            100 * (d - d_end) / a))
    if commands:
        lines += ["", "Runs:", ""] + ["    " + c for c in commands]
    with open(os.path.join(args.out, "run_length.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    T = np.array([r[0] for r in rows])
    a = np.array([r[1] for r in rows])
    ax.errorbar(T, 100 * np.array([r[2] for r in rows]) / a, yerr=100 * np.array([r[3] for r in rows]) / a,
                fmt="o-", capsize=3, label="half - full, mean of %d fills +- s.e." % args.fills)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("run length T [s]")
    ax.set_ylabel("tip amplitude change [%]")
    ax.set_title("%s, %g Hz: the step check against its runs' length" % (args.case, args.frequency), fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "run_length.png"), dpi=120)
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
