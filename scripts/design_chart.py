#!/usr/bin/python3
"""Design chart: the predicted peak attenuation of the paper's beam against the fill's sphere
count and sphere diameter, characterisations included, in one command.

    scripts/design_chart.py [--models lumped,eb-modal] [--ranks 2] [--out docs/design-chart]
                            [--only count|diameter] [--coupled N:D,...] [--maps-only]

Two families of fills in the paper's cavity, steel, the olson contact law (as the case files):

- COUNT: N spheres of 0.79 mm (the 512 fill's), N = 1, 8, 64, 128, 256 and 512 (512: 21 % of
  the cavity's volume). The axis stops there: the initial fill's lattice holds at most 968
  (dem/initial_fill.h), random close packing about 1450, and 2000 would fill 87 % of the
  cavity, more than any packing of equal spheres (74 %).
- DIAMETER: the paper's fill mass (one 6.35 mm sphere, 1.05 g) as N equal spheres,
  d = 6.35 mm / N^(1/3), N = 1 to 512; at 512 the paper's 0.79 mm (its fill 1.8 % lighter), so
  that the two families share that fill.

Each fill is characterised at 38 Hz over GAMMA (refined through lift-off, where the 200mV and
400mV peaks sit, docs/predict/README.md), the settled start, fills_per_cell() fills per cell,
at step_of(d); maps go to DIR/maps/, and a map already there is kept (delete it to redo it).
A map's cost is its cells' wall time summed (core-seconds, characterize/wall_time). Each map then predicts the first resonance of the
paper's beam with that fill at 200mV and 400mV (`pdamp predict` on
apps/cases/olson2003/spheres64_<level>.prm with the fill's particles/count and diameter, over
36.5-39.5 Hz at 1/80 Hz), and the peak attenuation is the undamped peak (the level: 0.2 or
0.4 mm) over the predicted peak, its band from the map's +-1 standard error. A fill whose
prediction is refused (it needs a level the map lacks) is reported and left out.
--coupled N:D,... checks those designs (count N, diameter D in mm) by full coupling on the
lumped model at 400mV: scripts/level_maps.py's points around the predicted peak.
Writes DIR/design.json, DIR/design_chart.png and DIR/table.md.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "apps"))
sys.path.insert(0, HERE)
import plot_sweep  # noqa: E402
from sweep_runner import MPI_ENV, mpi_command, run_sweep  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PAPER_D = 6.35e-3
COUNT = [(n, 0.79e-3) for n in (1, 8, 64, 128, 256, 512)]
DIAMETER = [(n, PAPER_D / n ** (1.0 / 3.0)) for n in (1, 2, 4, 8, 16, 27, 64, 125, 216)] + [(512, 0.79e-3)]
GAMMA = "0.25:1:0.25, 1.05:1.5:0.05, 1.6, 1.75, 2, 2.25, 2.5, 3, 3.5, 4"
GRID = "36.5:39.5:0.0125"
LEVELS = {"200mV": 0.2e-3, "400mV": 0.4e-3}


def fills_per_cell(n):
    """A few spheres are chaotic (a single one lands on different orbits from different
    starts): 4 fills per cell up to 8 spheres, one for a bed, whose spread between fills is
    within its errors (docs/characterize/README.md)."""
    return 4 if n <= 8 else 1


def step_of(d):
    """The map's step: 0.25 us for 0.79 mm spheres, where halving it moved the 512 fill's M*/m
    by at most 0.7 % of |M*| up to Gamma 20 (docs/characterize/README.md, the step of the 512
    fill), in proportion to the diameter for the others, so that every fill has as many steps
    per contact (the Hertz time at one impact speed is proportional to the diameter). The
    64 x 0.79 mm map at it against time/dt = auto, 3.6x finer: docs/design-chart/README.md.
    time/dt = auto bounds the worst impact at Gamma 4 and is 2.6-3.6x finer, at that cost."""
    return 2.5e-7 * d / 0.79e-3


def particles(n, d):
    return ["--set", f"particles/count={n}", "--set", f"particles/diameter={d:.6g}"]


def characterize(pdamp, n, d, path, ranks):
    cmd = mpi_command([pdamp, "characterize", os.path.join(ROOT, "apps", "cases", "olson2003", "fill64.prm"), "--quiet",
               "-o", path, "--set", f"characterize/gamma={GAMMA}", "--set", "characterize/thrown=false",
               "--set", f"characterize/seeds={fills_per_cell(n)}", "--set", f"time/dt={step_of(d):.4g}"] + particles(n, d),
                      ranks)
    t = time.time()
    r = subprocess.run(cmd, env=MPI_ENV, capture_output=True, text=True)
    if r.returncode != 0:
        # A map of some cells only (another rank stopped) is no map; the first error line says why.
        for leftover in (path, path + ".part"):
            if os.path.exists(leftover):
                os.remove(leftover)
        errors = [line for line in r.stderr.splitlines() if "error:" in line and "another rank" not in line]
        return None, (errors or r.stderr.strip().splitlines() or ["exit " + str(r.returncode)])[0]
    return time.time() - t, ""


def predict(pdamp, n, d, level, model, fill_map):
    cmd = [pdamp, "predict", os.path.join(ROOT, "apps", "cases", "olson2003", f"spheres64_{level}.prm"), "--json",
           "--quiet", "--fill-map", fill_map, "--set", f"structure/model={model}", "--set",
           f"sweep/frequencies={GRID}"] + particles(n, d)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip()
    return json.loads(r.stdout), ""


def name_of(n, d):
    return f"n{n}_d{1e3 * d:.4f}mm"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--models", default="lumped,eb-modal")
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks per characterisation and coupled sweep")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "design-chart"))
    parser.add_argument("--only", choices=["count", "diameter"], default=None)
    parser.add_argument("--coupled", default="", metavar="N:D,...", help="designs to check by full coupling [count:mm]")
    parser.add_argument("--maps-only", action="store_true",
                        help="characterise nothing: chart the fills whose maps are in DIR/maps, list the others")
    parser.add_argument("--checks-only", action="store_true",
                        help="only the --coupled checks, into DIR/coupled/ (their maps must exist); no chart")
    parser.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    args = parser.parse_args(argv)
    if args.checks_only:
        for design in [x for x in args.coupled.split(",") if x]:
            n, d = int(design.split(":")[0]), 1e-3 * float(design.split(":")[1])
            print(json.dumps(check(args, n, d)), flush=True)
        return 0
    families = {"count": COUNT, "diameter": DIAMETER}
    if args.only:
        families = {args.only: families[args.only]}
    os.makedirs(os.path.join(args.out, "maps"), exist_ok=True)
    models = [m for m in args.models.split(",") if m]
    fills = sorted({f for fam in families.values() for f in fam})
    costs, refused, rows = {}, [], []
    started = time.time()
    for n, d in fills:
        path = os.path.join(args.out, "maps", name_of(n, d) + ".h5")
        if not os.path.isfile(path) and args.maps_only:
            refused.append(dict(n=n, d=d, why="no map (--maps-only)"))
            continue
        if not os.path.isfile(path):
            wall, why = characterize(args.pdamp, n, d, path, args.ranks)
            if wall is None:
                refused.append(dict(n=n, d=d, why=why))
                print(f"{n} x {1e3 * d:.3f} mm: not characterised: {why}", flush=True)
                continue
            print(f"{n} x {1e3 * d:.3f} mm: characterised in {wall:.0f} s", flush=True)
        with h5py.File(path, "r") as f:
            costs[name_of(n, d)] = float(np.sum(f["characterize/wall_time"]))
        for model in models:
            for level, undamped in LEVELS.items():
                t = time.time()
                p, why = predict(args.pdamp, n, d, level, model, path)
                if p is None:
                    refused.append(dict(n=n, d=d, model=model, level=level, why=why))
                    continue
                a = np.array(p["up_tip_amplitude"], float)
                k = int(np.nanargmax(a))
                rows.append(dict(n=n, d=d, model=model, level=level, peak=float(a[k]),
                                 low=float(p["up_tip_amplitude_low"][k]), high=float(p["up_tip_amplitude_high"][k]),
                                 at=float(p["frequency"][k]), gamma=float(p["up_gamma"][k]),
                                 attenuation=undamped / float(a[k]), wall=time.time() - t))
    checks = []
    for design in [x for x in args.coupled.split(",") if x]:
        n, d = int(design.split(":")[0]), 1e-3 * float(design.split(":")[1])
        checks.append(check(args, n, d))
    with open(os.path.join(args.out, "design.json"), "w") as out:
        json.dump(dict(rows=rows, refused=refused, characterize_s=costs, coupled=checks), out, indent=1)
    plot(rows, checks, families, models, os.path.join(args.out, "design_chart.png"))
    write_table(rows, refused, costs, checks, families, os.path.join(args.out, "table.md"), time.time() - started)
    print(open(os.path.join(args.out, "table.md")).read())
    return 0


def check(args, n, d):
    """One design by full coupling (lumped, 400mV): points around its predicted peak, the
    prediction on the same points beside it. A coupled file already in DIR/coupled is read, not
    run again."""
    same_count = [dd for nn, dd in COUNT + DIAMETER if nn == n]
    if same_count:  # the family's exact diameter for one given to a few digits
        d = min(same_count, key=lambda x: abs(x - d))
    path = os.path.join(args.out, "maps", name_of(n, d) + ".h5")
    p, why = predict(args.pdamp, n, d, "400mV", "lumped", path)
    if p is None:
        return dict(n=n, d=d, why=why)
    f_peak = p["frequency"][int(np.nanargmax(p["up_tip_amplitude"]))]
    points = sorted(set([37.0, 38.0] + [round(f_peak + x, 4) for x in (-0.3, -0.15, -0.05, 0.0, 0.05, 0.15, 0.3)]))
    output = os.path.join(args.out, "coupled", name_of(n, d) + "_400mV.h5")
    os.makedirs(os.path.dirname(output), exist_ok=True)
    case = os.path.join(ROOT, "apps", "cases", "olson2003", "spheres64_400mV.prm")
    settings = ["structure/model=lumped", "sweep/mode=fresh", "sweep/starts=steady", "sweep/refine_rounds=0",
                "time/max=6", "time/dt=auto", f"particles/count={n}", f"particles/diameter={d:.6g}",
                "sweep/frequencies=" + ", ".join(f"{x:g}" for x in points)]
    if os.path.isfile(output):
        cmd = "(read) " + os.path.relpath(output, ROOT)
    else:
        cmd = run_sweep(args.pdamp, case, output, settings, args.ranks)[1]
    data = plot_sweep.read_sweep(output)
    wall = float(np.sum(data["wall_time"]))
    k = int(np.argmax(data["tip_amplitude"]))
    cmd_same = [args.pdamp, "predict", case, "--json", "--quiet", "--fill-map", path, "--set", "structure/model=lumped",
                "--set", "sweep/frequencies=" + ", ".join(f"{x:.10g}" for x in sorted(data["frequency"]))]
    r = subprocess.run(cmd_same + particles(n, d), capture_output=True, text=True)
    same = json.loads(r.stdout) if r.returncode == 0 else None
    row = dict(n=n, d=d, coupled=float(data["tip_amplitude"][k]), coupled_se=float(data["tip_amplitude_stderr"][k]),
               at=float(data["frequency"][k]), wall=wall, command=cmd)
    if same is not None:
        j = int(np.nanargmax(same["up_tip_amplitude"]))
        row.update(predicted=float(same["up_tip_amplitude"][j]),
                   predicted_half_band=0.5 * (same["up_tip_amplitude_high"][j] - same["up_tip_amplitude_low"][j]))
        row["z"] = (row["predicted"] - row["coupled"]) / math.hypot(row["coupled_se"], row["predicted_half_band"])
    return row


def plot(rows, checks, families, models, output):
    fig, axes = plt.subplots(1, len(families), figsize=(5.5 * len(families), 4.5), squeeze=False)
    for ax, (family, members) in zip(axes[0], families.items()):
        for model in models:
            for c, level in enumerate(LEVELS):
                pts = [r for r in rows if r["model"] == model and r["level"] == level and (r["n"], r["d"]) in members]
                pts.sort(key=lambda r: r["n"])
                x = [r["n"] if family == "count" else 1e3 * r["d"] for r in pts]
                att = [r["attenuation"] for r in pts]
                err = [[r["attenuation"] - LEVELS[level] / r["high"] for r in pts],
                       [LEVELS[level] / r["low"] - r["attenuation"] for r in pts]]
                ax.errorbar(x, att, yerr=err, marker="o" if model == "lumped" else "s", color=f"C{c}",
                            linestyle="-" if model == "lumped" else "--", markersize=4, capsize=2,
                            markerfacecolor=None if model == "lumped" else "none", label=f"{level}, {model}")
        for r in checks:
            if "coupled" in r and (r["n"], r["d"]) in members:
                x = r["n"] if family == "count" else 1e3 * r["d"]
                ax.errorbar([x], [LEVELS["400mV"] / r["coupled"]], yerr=[2 * LEVELS["400mV"] * r["coupled_se"] /
                                                                         r["coupled"] ** 2],
                            marker="*", markersize=10, color="C1", linestyle="none", capsize=2)
        ax.set_xscale("log")
        ax.set_xlabel("spheres (0.79 mm each)" if family == "count" else "sphere diameter [mm] (the paper's fill mass)")
        ax.set_ylabel("predicted peak attenuation (undamped / damped peak)")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=7, title="stars: full coupling, lumped, 400mV (+-2 s.e.)", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    plt.close(fig)


def write_table(rows, refused, costs, checks, families, output, total):
    with open(output, "w") as t:
        t.write("| fill | model | level | predicted peak [mm] (band) at [Hz], Gamma | peak attenuation (band) |\n"
                "|---|---|---|---|---|\n")
        for r in sorted(rows, key=lambda r: (r["d"], r["n"], r["model"], r["level"])):
            t.write(f"| {r['n']} x {1e3 * r['d']:.3f} mm | {r['model']} | {r['level']} | {1e3 * r['peak']:.4f} "
                    f"({1e3 * r['low']:.4f}-{1e3 * r['high']:.4f}) at {r['at']:.4f}, {r['gamma']:.2f} | "
                    f"{r['attenuation']:.3f} ({LEVELS[r['level']] / r['high']:.3f}-{LEVELS[r['level']] / r['low']:.3f}) |\n")
        if checks:
            t.write("\nFull coupling (lumped, 400mV, points around the predicted peak) against the prediction on "
                    "the same points:\n\n| fill | coupled peak [mm] +- s.e. at [Hz] | predicted [mm] +- half band | z | "
                    "points' wall, summed [s] |\n|---|---|---|---|---|\n")
            for r in checks:
                if "coupled" not in r:
                    t.write(f"| {r['n']} x {1e3 * r['d']:.3f} mm | not run: {r['why']} | | | |\n")
                    continue
                t.write(f"| {r['n']} x {1e3 * r['d']:.3f} mm | {1e3 * r['coupled']:.4f} +- {1e3 * r['coupled_se']:.2g} "
                        f"at {r['at']:.3f} | {1e3 * r.get('predicted', float('nan')):.4f} +- "
                        f"{1e3 * r.get('predicted_half_band', float('nan')):.2g} | {r.get('z', float('nan')):+.1f} | "
                        f"{r['wall']:.0f} |\n")
        if refused:
            t.write("\nLeft out:\n\n")
            for r in refused:
                t.write(f"- {r['n']} x {1e3 * r['d']:.3f} mm{', ' + r['model'] + ' ' + r['level'] if 'model' in r else ''}:"
                        f" {r['why']}\n")
        t.write(f"\nCharacterisations: {sum(costs.values()):.0f} core-seconds ("
                + ", ".join(f"{k} {v:.0f} s" for k, v in costs.items()) + f"); predictions: "
                f"{sum(r['wall'] for r in rows):.1f} s for {len(rows)}; the whole run {total:.0f} s.\n")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
