#!/usr/bin/python3
"""Predict every damped curve of a validation set from fill maps and compare it with the coupled one.

    scripts/compare_predicted.py --map one_sphere=MAP1.h5 --map spheres64=MAP64.h5 --map spheres512=MAP512.h5
                                 [--set-dir docs/olson2003/set] [--models lumped,eb-modal]
                                 [--levels 200mV,400mV] [--start settled|thrown] [--out DIR]

For each model, level and damped case of --set-dir (the sweeps of scripts/validate_olson2003.py)
whose fill has a map, `pdamp predict` runs the case's file on the model over a fine grid
(GRID) joined with the coupled curve's own frequencies, and writes DIR/<model>/<case>_<level>.h5.
Each coupled curve is compared with the predicted branch a sweep in its direction follows
(increasing and fresh: up; decreasing: down):

- on the coupled curve's own frequencies (those within the maps' reach), so that both peaks are
  the largest point of one grid and both band means come from the same interpolation
  (validate_olson2003.band_mean): the differences in units of their combined standard error,
  z = (predicted - coupled) / hypot(s.e. coupled, s.e. predicted), where the prediction's
  standard error is half its band (the map moved by +-1 standard error), and the resonance's
  difference against the two grids' brackets;
- and the predicted curve's own peak on the fine grid (what the prediction says the peak is).

Writes DIR/table.md and DIR/<level>_<model>.png (coupled and predicted on one figure).
"""
import argparse
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "apps"))
sys.path.insert(0, HERE)
import plot_sweep  # noqa: E402
from validate_olson2003 import BAND, LABELS, VARIANTS, band_mean  # noqa: E402

DAMPED = ["one_sphere", "spheres64", "spheres512", "one_sphere_fresh"]
# The first resonance's band at 1/80 Hz: a tenth of the damped half-power width (~0.15 Hz),
# inside a 38 Hz map's reach (36.1-39.9 Hz at the default 5 %).
GRID = np.round(np.arange(36.5, 38.5 + 1e-9, 0.0125), 6)
REACH = (36.1, 39.9)


def predict(pdamp, case_file, model, frequencies, fill_map, start, output):
    cmd = [pdamp, "predict", case_file, "--quiet", "--fill-map", fill_map, "--start", start, "-o", output,
           "--set", f"structure/model={model}",
           "--set", "sweep/frequencies=" + ", ".join(f"{f:.10g}" for f in frequencies)]
    t = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    shown = [os.path.relpath(c, ROOT) if os.path.isabs(c) else c for c in cmd[:12]]
    return time.time() - t, " ".join(shown + ["--set", "'sweep/frequencies=(GRID and the coupled curve's)'"])


def branch(data, direction, frequencies=None):
    """A predicted branch (direction +1 or -1): frequency, amplitude, low, high, at the given
    frequencies if any (those where the branch has a stable response)."""
    sel = data["direction"] == direction
    f, a, lo, hi = (data[k][sel] for k in ("frequency", "tip_amplitude", "tip_amplitude_low", "tip_amplitude_high"))
    if frequencies is not None:
        keep = np.isin(np.round(f, 6), np.round(frequencies, 6))
        f, a, lo, hi = f[keep], a[keep], lo[keep], hi[keep]
    order = np.argsort(f)
    return f[order], a[order], lo[order], hi[order]


def branches_differ(data):
    """Whether the increasing and decreasing branches differ anywhere (more than one stable response)."""
    up, down = branch(data, 1), branch(data, -1)
    return len(up[0]) != len(down[0]) or not np.allclose(up[1], down[1], rtol=1e-9, atol=0.0)


def z(difference, *errors):
    e = math.sqrt(sum(x * x for x in errors))
    return difference / e if e > 0 else float("inf") * np.sign(difference)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--map", action="append", default=[], metavar="CASE=MAP.h5", help="a fill map per case")
    parser.add_argument("--set-dir", default=os.path.join(ROOT, "docs", "olson2003", "set"))
    parser.add_argument("--models", default="lumped,eb-modal")
    parser.add_argument("--levels", default="200mV,400mV")
    parser.add_argument("--start", default="settled", choices=["settled", "thrown"])
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "predict", "set"))
    parser.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    args = parser.parse_args(argv)
    maps = {}
    for m in args.map:
        case, _, path = m.partition("=")
        if case not in DAMPED[:3] or not path:
            print(f"compare_predicted.py: error: --map {m}: not one of {', '.join(DAMPED[:3])}=MAP.h5", file=sys.stderr)
            return 2
        maps[case] = os.path.abspath(path)
    maps["one_sphere_fresh"] = maps.get("one_sphere")
    rows, commands, walls = [], [], []
    for model in [m for m in args.models.split(",") if m]:
        os.makedirs(os.path.join(args.out, model), exist_ok=True)
        for level in [v for v in args.levels.split(",") if v]:
            figure = []
            for case in DAMPED:
                coupled_file = os.path.join(args.set_dir, model, f"{case}_{level}.h5")
                if not maps.get(case) or not os.path.isfile(coupled_file):
                    continue
                coupled = plot_sweep.read_sweep(coupled_file)
                within = [f for f in coupled["frequency"] if REACH[0] <= f <= REACH[1]]
                frequencies = np.unique(np.round(np.concatenate([GRID, within]), 6))
                base = VARIANTS.get(case, (case, {}))[0]
                output = os.path.join(args.out, model, f"{case}_{level}.h5")
                case_file = os.path.join(ROOT, "apps", "cases", "olson2003", f"{base}_{level}.prm")
                wall, cmd = predict(args.pdamp, case_file, model, frequencies, maps[case], args.start, output)
                commands.append(cmd)
                walls.append(wall)
                predicted = plot_sweep.read_sweep(output)
                if case != "one_sphere_fresh":
                    figure += [(coupled_file, LABELS[case] + ", coupled"), (output, LABELS[case])]
                for suffix, f, a, conv, d, se, st in plot_sweep.curves(coupled):
                    if st == 2:
                        continue  # a thrown start runs only where the others disagree: no curve
                    keep = (f >= REACH[0]) & (f <= REACH[1])
                    f, a, se = f[keep], a[keep], se[keep]
                    pf, pa, plo, phi = branch(predicted, -1 if d < 0 else 1, f)
                    if len(pf) != len(f):
                        print(f"{model} {level} {case}{suffix}: the branch has no stable response at "
                              f"{sorted(set(np.round(f, 4)) - set(np.round(pf, 4)))} Hz", file=sys.stderr)
                        continue
                    kc, kp = int(np.argmax(a)), int(np.argmax(pa))
                    bracket = lambda x, k: 0.5 * (x[k + 1] - x[k - 1]) if 0 < k < len(x) - 1 else float("nan")
                    bc, bc_se = band_mean(f, a, se)
                    bp = band_mean(pf, pa)[0]
                    bp_se = 0.5 * (band_mean(pf, phi)[0] - band_mean(pf, plo)[0])
                    ff, fa, flo, fhi = branch(predicted, -1 if d < 0 else 1)
                    kf = int(np.argmax(fa))
                    rows.append(dict(model=model, level=level, curve=LABELS[case] + suffix,
                                     fc=f[kc], fc_b=bracket(f, kc), ac=a[kc], ac_se=se[kc],
                                     fp=pf[kp], ap=pa[kp], ap_se=0.5 * (phi[kp] - plo[kp]),
                                     z_peak=z(pa[kp] - a[kc], se[kc], 0.5 * (phi[kp] - plo[kp])),
                                     bc=bc, bc_se=bc_se, bp=bp, bp_se=bp_se, z_band=z(bp - bc, bc_se, bp_se),
                                     ff=ff[kf], fa=fa[kf], flo=flo[kf], fhi=fhi[kf], multi=branches_differ(predicted)))
            if figure:
                plot_sweep.plot(figure, os.path.join(args.out, f"{level}_{model}.png"),
                                f"Predicted (lines, band +-1 s.e. of the map) and coupled ({level}, {model})",
                                zoom=BAND)
    with open(os.path.join(args.out, "table.md"), "w") as t:
        t.write("| model | level | coupled curve | coupled peak [mm] +- s.e. at [Hz] +- bracket | predicted on its "
                "grid [mm] +- half band at [Hz] | z peak | band mean coupled [mm] | predicted | z band | "
                "predicted peak, fine grid [mm] (band) at [Hz] | up and down differ |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            fb = f"{r['fc_b']:.3f}" if r["fc_b"] == r["fc_b"] else "grid end"
            t.write(f"| {r['model']} | {r['level']} | {r['curve']} | {1e3 * r['ac']:.4f} +- {1e3 * r['ac_se']:.2g} at "
                    f"{r['fc']:.3f} +- {fb} | {1e3 * r['ap']:.4f} +- {1e3 * r['ap_se']:.2g} at {r['fp']:.3f} | "
                    f"{r['z_peak']:+.1f} | {1e3 * r['bc']:.4f} +- {1e3 * r['bc_se']:.2g} | {1e3 * r['bp']:.4f} +- "
                    f"{1e3 * r['bp_se']:.2g} | {r['z_band']:+.1f} | {1e3 * r['fa']:.4f} ({1e3 * r['flo']:.4f}-"
                    f"{1e3 * r['fhi']:.4f}) at {r['ff']:.4f} | {'yes' if r['multi'] else 'no'} |\n")
        t.write(f"\n{len(walls)} predictions, {sum(walls):.1f} s in all (each {min(walls, default=0):.2f}-"
                f"{max(walls, default=0):.2f} s, the program's start included).\n\nCommands:\n\n")
        for c in commands:
            t.write(f"    {c}\n")
    print(open(os.path.join(args.out, "table.md")).read())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
