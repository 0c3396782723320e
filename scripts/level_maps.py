#!/usr/bin/python3
"""Level maps: the first resonance's attenuation by each fill against drive level, predicted.

    scripts/level_maps.py --map one_sphere=MAP1.h5 --map spheres64=MAP64.h5 --map spheres512=MAP512.h5
                          [--models lumped,eb-modal] [--levels 0.3:10:16] [--set-dir docs/olson2003/set]
                          [--out docs/level-maps]

The drive level is the undamped beam's resonant tip acceleration in g (its resonant amplitude
times omega_r^2: 200mV = 0.2 mm at 38.056 Hz = 1.166 g), from 0.3 to 10 g on a geometric grid of
N levels (--levels LO:HI:N). At each level `pdamp predict` runs the fill's case
(apps/cases/olson2003/<case>_200mV.prm) with drive/level = force, the force scaled from the
200mV one (the structure is linear), over the first resonance (36.5-39.5 Hz at 1/80 Hz, a
tenth of the damped half-power width), and reports per fill and model:

- peak attenuation: the undamped peak (the level itself, as an amplitude) over the predicted
  peak of the increasing branch, with the band of the map's +-1 standard error;
- band-mean attenuation: the added-mass beam's mean tip amplitude over 37-38 Hz (the set's
  added-mass curve at 200mV, scaled with the level) over the predicted one's
  (validate_olson2003.band_mean);
- where the decreasing branch's peak differs from the increasing one's (more than one stable
  response, where an increasing and a decreasing sweep jump), its peak too.

The coupled curves of --set-dir (the committed set: 200mV and 400mV) are drawn on the same
chart with their error bars. --coupled G1,G2 adds full-coupling sweeps at those levels [g] on
--coupled-model (COUPLED below: 37 and 38 Hz and a few points around the predicted peak, the
steady start, no refinement),
written to DIR/coupled/<case>_<G>g.h5; files already there are drawn without --coupled. A level
where the prediction leaves a map (exit 2) is reported and left out. Writes DIR/levels.json,
DIR/level_map.png and DIR/table.md.
"""
import argparse
import json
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
from sweep_runner import run_sweep  # noqa: E402
from validate_olson2003 import BAND, LABELS, band_mean  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FILLS = ["one_sphere", "spheres64", "spheres512"]
# The coupled checks: points over the band, denser near the predicted peak (37.5-37.6 Hz), the
# steady start; the 512 fill at 0.45 us (as the set: 0.5 us gives its fastest contact fewer than
# 3 steps) and fewer, shorter points (~300 s of wall per point).
# The points: the band's ends and offsets [Hz] from the predicted peak (the single sphere's
# moves above 38 Hz at high levels, its apparent mass turning negative).
# The single sphere, whose coupled orbit need not be the map's, also on 37-39 Hz every 0.2 Hz
# (its points cost ~10 s).
COUPLED = {"one_sphere": ((-0.05, 0.0, 0.05), list(np.round(np.arange(37.0, 39.01, 0.2), 3)), {}),
           "spheres64": ((-0.3, -0.15, -0.05, 0.0, 0.05, 0.15, 0.3), [], {"time/max": "6"}),
           "spheres512": ((-0.15, 0.0, 0.15), [], {"time/max": "4", "time/dt": "4.5e-7"})}
COMMON = {"sweep/mode": "fresh", "sweep/starts": "steady", "sweep/refine_rounds": "0"}
GRID = "36.5:39.5:0.0125"
REACH = (36.1, 39.9)  # a 38 Hz map's, at predict's default 5 %
G = 9.80665


def run_predict(pdamp, case, model, fill_map, extra):
    cmd = [pdamp, "predict", case, "--json", "--quiet", "--fill-map", fill_map, "--set", f"structure/model={model}",
           "--set", f"sweep/frequencies={GRID}"] + extra
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 2:
        return None, r.stderr.strip()
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout), ""


def undamped_peak(set_dir, model, level):
    """Resonant frequency [Hz] and amplitude [m] of the set's undamped curve."""
    d = plot_sweep.read_sweep(os.path.join(set_dir, model, f"undamped_{level}.h5"))
    k = int(np.argmax(d["tip_amplitude"]))
    return float(d["frequency"][k]), float(d["tip_amplitude"][k])


def added_mass_band(set_dir, model):
    d = plot_sweep.read_sweep(os.path.join(set_dir, model, "added_mass_200mV.h5"))
    o = np.argsort(d["frequency"])
    return band_mean(d["frequency"][o], d["tip_amplitude"][o])[0]


def coupled_points(path, g_level, amplitude_level, added_band):
    """The coupled curves of a sweep file at a level: (level in g, peak attenuation and its
    error, band-mean attenuation and its error, label) per curve."""
    if not os.path.isfile(path):
        return []
    out = []
    for suffix, f, a, conv, d, se, st in plot_sweep.curves(plot_sweep.read_sweep(path)):
        if st == 2:
            continue
        k = int(np.argmax(a))
        att = amplitude_level / a[k]
        band, band_se = band_mean(f, a, se)
        batt = added_band / band
        out.append((g_level, att, att * se[k] / a[k], batt, batt * band_se / band, suffix))
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--map", action="append", default=[], metavar="CASE=MAP.h5")
    parser.add_argument("--models", default="lumped,eb-modal")
    parser.add_argument("--levels", default="0.3:10:16", metavar="LO:HI:N", help="undamped resonant tip acceleration [g]")
    parser.add_argument("--set-dir", default=os.path.join(ROOT, "docs", "olson2003", "set"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "level-maps"))
    parser.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    parser.add_argument("--coupled", default="", metavar="G1,G2", help="levels [g] to check by full coupling")
    parser.add_argument("--coupled-model", default="lumped")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks per coupled sweep")
    args = parser.parse_args(argv)
    maps = {}
    for m in args.map:
        case, _, path = m.partition("=")
        if case not in FILLS or not path:
            print(f"level_maps.py: error: --map {m}: not one of {', '.join(FILLS)}=MAP.h5", file=sys.stderr)
            return 2
        maps[case] = os.path.abspath(path)
    try:
        lo, hi, n = args.levels.split(":")
        levels = np.geomspace(float(lo), float(hi), int(n))
    except ValueError:
        print(f"level_maps.py: error: --levels {args.levels}: not LO:HI:N", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    models = [m for m in args.models.split(",") if m]
    results, refused, coupled, started = [], [], [], time.time()
    walls = []
    for model in models:
        f_r, a_200 = undamped_peak(args.set_dir, model, "200mV")
        g_200 = a_200 * (2 * math.pi * f_r) ** 2 / G  # the 200mV level in g
        band_200 = added_mass_band(args.set_dir, model)
        for case, fill_map in maps.items():
            case_file = os.path.join(ROOT, "apps", "cases", "olson2003", f"{case}_200mV.prm")
            base, _ = run_predict(args.pdamp, case_file, model, fill_map, [])
            if base is None:
                raise RuntimeError(f"{case} {model}: the 200mV prediction is refused: {_}")
            force_200 = base["tip_force"]
            checks = [(level, os.path.join(args.set_dir, model, f"{case}_{level}.h5"), scale)
                      for level, scale in (("200mV", 1.0), ("400mV", 2.0))]
            os.makedirs(os.path.join(args.out, "coupled"), exist_ok=True)
            for g_check in [float(x) for x in args.coupled.split(",") if x] if model == args.coupled_model else []:
                drive = ["drive/level=force", f"drive/force={g_check / g_200 * force_200:.12g}"]
                at, _ = run_predict(args.pdamp, case_file, model, fill_map, [x for d in drive for x in ("--set", d)])
                if at is None:
                    print(f"coupled {case} {g_check:g} g: not run, the prediction is refused: {_}", file=sys.stderr)
                    continue
                f_peak = at["frequency"][int(np.nanargmax(at["up_tip_amplitude"]))]
                offsets, fixed, extra = COUPLED[case]
                points = sorted(set([BAND[0], BAND[1]] + [float(x) for x in fixed] +
                                    [round(f_peak + d, 4) for d in offsets]))
                settings = [f"{k}={v}" for k, v in {**COMMON, **extra}.items()]
                settings += [f"structure/model={model}", "sweep/frequencies=" + ", ".join(f"{x:g}" for x in points)]
                settings += drive
                output = os.path.join(args.out, "coupled", f"{case}_{g_check:g}g.h5")
                wall, cmd = run_sweep(args.pdamp, case_file, output, settings, args.ranks)
                print(f"coupled {case} {g_check:g} g: {wall:.0f} s: {cmd}", flush=True)
            if model == args.coupled_model:
                for name in sorted(os.listdir(os.path.join(args.out, "coupled"))):
                    if name.startswith(case + "_") and name.endswith("g.h5"):
                        g_check = float(name[len(case) + 1:-4])
                        checks.append((f"{g_check:g} g", os.path.join(args.out, "coupled", name), g_check / g_200))
            for level, path, scale in checks:
                if not os.path.isfile(path):
                    continue
                # The prediction on the coupled curve's own frequencies: both peaks the largest
                # point of one grid.
                fc = sorted(set(float(x) for x in plot_sweep.read_sweep(path)["frequency"]
                                if REACH[0] <= x <= REACH[1]))
                same, _ = run_predict(args.pdamp, case_file, model, fill_map,
                                      ["--set", "drive/level=force", "--set", f"drive/force={scale * force_200:.12g}",
                                       "--set", "sweep/frequencies=" + ", ".join(f"{x:.10g}" for x in fc)])
                for c in coupled_points(path, scale * g_200, scale * a_200, scale * band_200):
                    row = dict(model=model, case=case, level=level, g=c[0], peak=c[1], peak_err=c[2], band=c[3],
                               band_err=c[4], curve=c[5], predicted_same_grid=float("nan"), z=float("nan"))
                    if same is not None:
                        key = "down" if "decreasing" in c[5] else "up"
                        k = int(np.nanargmax(same[f"{key}_tip_amplitude"]))
                        a = same[f"{key}_tip_amplitude"][k]
                        half = 0.5 * (same[f"{key}_tip_amplitude_high"][k] - same[f"{key}_tip_amplitude_low"][k])
                        att = scale * a_200 / a
                        row["predicted_same_grid"] = att
                        row["z"] = (att - c[1]) / math.hypot(c[2], att * half / a)
                    coupled.append(row)
            for g_level in levels:
                scale = g_level / g_200
                t = time.time()
                d, why = run_predict(args.pdamp, case_file, model, fill_map,
                                     ["--set", "drive/level=force", "--set", f"drive/force={scale * force_200:.12g}"])
                walls.append(time.time() - t)
                if d is None:
                    refused.append(dict(model=model, case=case, g=float(g_level), why=why))
                    continue
                f = np.array(d["frequency"])
                row = dict(model=model, case=case, g=float(g_level), undamped=scale * a_200,
                           added_band=scale * band_200)
                for name in ("up", "down"):
                    a = np.array(d[f"{name}_tip_amplitude"], float)
                    lo_, hi_ = np.array(d[f"{name}_tip_amplitude_low"], float), np.array(d[f"{name}_tip_amplitude_high"], float)
                    ok = ~np.isnan(a)
                    k = int(np.nanargmax(a))
                    row[name] = dict(peak=float(a[k]), low=float(lo_[k]), high=float(hi_[k]), at=float(f[k]),
                                     gamma=float(d[f"{name}_gamma"][k]),
                                     band=band_mean(f[ok], a[ok])[0], band_low=band_mean(f[ok], lo_[ok])[0],
                                     band_high=band_mean(f[ok], hi_[ok])[0])
                row["branches"] = int(max(d["responses_per_frequency"]))
                results.append(row)
    with open(os.path.join(args.out, "levels.json"), "w") as out:
        json.dump(dict(levels_g=list(map(float, levels)), predicted=results, refused=refused, coupled=coupled), out,
                  indent=1)
    plot(results, coupled, models, os.path.join(args.out, "level_map.png"))
    write_table(results, refused, coupled, os.path.join(args.out, "table.md"), walls, time.time() - started)
    print(open(os.path.join(args.out, "table.md")).read())
    return 0


def plot(results, coupled, models, output):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    styles = {"lumped": "-", "eb-modal": "--"}
    colours = {"one_sphere": "C0", "spheres64": "C1", "spheres512": "C2"}
    for model in models:
        for case in FILLS:
            rows = [r for r in results if r["model"] == model and r["case"] == case]
            if not rows:
                continue
            g = np.array([r["g"] for r in rows])
            for ax, (key, ref) in zip(axes, (("peak", "undamped"), ("band", "added_band"))):
                lo = "low" if key == "peak" else "band_low"
                hi = "high" if key == "peak" else "band_high"
                att = np.array([r[ref] / r["up"][key] for r in rows])
                band = (np.array([r[ref] / r["up"][hi] for r in rows]), np.array([r[ref] / r["up"][lo] for r in rows]))
                ax.plot(g, att, styles[model], color=colours[case], label=f"{LABELS[case]}, {model}")
                ax.fill_between(g, band[0], band[1], color=colours[case], alpha=0.2, linewidth=0)
                down = np.array([r[ref] / r["down"][key] for r in rows])
                if not np.allclose(down, att):
                    ax.plot(g, down, ":", color=colours[case])
            pts = [c for c in coupled if c["model"] == model and c["case"] == case]
            for ax, key in zip(axes, ("peak", "band")):
                ax.errorbar([c["g"] for c in pts], [c[key] for c in pts], yerr=[2 * c[key + "_err"] for c in pts],
                            fmt="o" if model == "lumped" else "s", color=colours[case], markersize=4,
                            markerfacecolor="none" if model != "lumped" else None, capsize=2, linestyle="none")
    for ax, title in zip(axes, ("peak attenuation (undamped peak / damped peak)",
                                f"band-mean attenuation {BAND[0]:g}-{BAND[1]:g} Hz (added mass / damped)")):
        ax.set_xscale("log")
        ax.set_xlabel("drive level: undamped resonant tip acceleration [g]")
        ax.set_title(title, fontsize=9)
        ax.grid(True, which="both", linewidth=0.3)
        for g0, name in ((1.166, "200mV"), (2.332, "400mV")):
            ax.axvline(g0, color="grey", linewidth=0.6)
            ax.text(g0, 0.55, " " + name, fontsize=7, ha="left", va="top", transform=ax.get_xaxis_transform())
    axes[0].legend(fontsize=7, title="lines: predicted (band +-1 s.e. of the map; dotted: decreasing branch)\n"
                                     "markers: coupled set, +-2 s.e.", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    plt.close(fig)


def write_table(results, refused, coupled, output, walls, total):
    with open(output, "w") as t:
        t.write("| model | fill | level [g] | predicted peak [mm] (band) at [Hz], Gamma | peak attenuation (band) | "
                "band mean [mm] | band-mean attenuation (band) | decreasing branch's peak [mm] | stable responses "
                "at most |\n|---|---|---|---|---|---|---|---|---|\n")
        for r in results:
            u = r["up"]
            down = f"{1e3 * r['down']['peak']:.4f}" if abs(r["down"]["peak"] - u["peak"]) > 1e-9 * u["peak"] else "same"
            t.write(f"| {r['model']} | {LABELS[r['case']]} | {r['g']:.3g} | {1e3 * u['peak']:.4f} ({1e3 * u['low']:.4f}-"
                    f"{1e3 * u['high']:.4f}) at {u['at']:.4f}, {u['gamma']:.2f} | {r['undamped'] / u['peak']:.3f} "
                    f"({r['undamped'] / u['high']:.3f}-{r['undamped'] / u['low']:.3f}) | {1e3 * u['band']:.4f} | "
                    f"{r['added_band'] / u['band']:.3f} ({r['added_band'] / u['band_high']:.3f}-"
                    f"{r['added_band'] / u['band_low']:.3f}) | {down} | {r['branches']} |\n")
        t.write("\nCoupled (the set's sweeps and the checks of --coupled), and the prediction on the coupled curve's own "
                "frequencies (both peaks the largest point of one grid; z in their combined errors):\n\n"
                "| model | fill | curve | level [g] | peak attenuation +- s.e. | predicted, same grid | z | "
                "band-mean attenuation +- s.e. |\n|---|---|---|---|---|---|---|---|\n")
        for c in coupled:
            t.write(f"| {c['model']} | {LABELS[c['case']]} | {c['level']}{c['curve']} | {c['g']:.3g} | {c['peak']:.3f} +- "
                    f"{c['peak_err']:.3f} | {c['predicted_same_grid']:.3f} | {c['z']:+.1f} | {c['band']:.3f} +- "
                    f"{c['band_err']:.3f} |\n")
        if refused:
            t.write("\nRefused (the prediction leaves the map):\n\n")
            for r in refused:
                t.write(f"- {r['model']}, {LABELS[r['case']]}, {r['g']:.3g} g: {r['why']}\n")
        t.write(f"\n{len(walls)} predictions in {sum(walls):.1f} s ({total:.0f} s with the reading of the set).\n")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
