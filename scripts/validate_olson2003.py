#!/usr/bin/python3
"""Run the Olson (2003) validation set and write the paper's Figs. 4-7 and a table.

    scripts/validate_olson2003.py [--models lumped,eb-modal,solid-modal] [--profile full|converged|reduced|quick]
                                  [--levels 200mV,400mV] [--cases ...] [--ranks N] [--out DIR]

Each of the ten shipped cases of apps/cases/olson2003/ (undamped, added mass, 1 x 6.35 mm,
64 x 1.59 mm, 512 x 0.79 mm, at 200mV and 400mV) is swept with `pdamp sweep` on each model;
results go to DIR/<model>/<case>.h5, figures to DIR/fig4..fig7_<model>.png (tip displacement
against frequency, as the paper's figures) and the table to DIR/table.md: resonant frequency
and peak amplitude of every curve (its largest point: each sweep refines its grid at the peak,
coupling/sweep_refinement.h; the frequency +- half the span of its neighbours), the
accelerometer-processed peak (the paper's test processing), attenuation against the undamped
peak of the same level and model with its error, the band mean, points (steady, bouncing,
carried rigid by particles/model = auto or rigid),
simulated time per point and wall time, and with --check-step the step check of each damped curve
(`pdamp sweep --check-step`: its peak and flank point at half the step, 3 fills, the change of the
tip amplitude in per cent +- its standard error, coupling/step_check.h). The figures draw each curve's accelerometer amplitude
beside it, dotted. DIR/budget.md is each damped curve's error budget (scripts/error_budget.py:
chaos, step, stopping rule, modal truncation, fill model, combined). The modal models choose
their modes (structure/modes = auto).

--profile converged is the reduced grids at the answer-aimed step (time/dt = auto), the 512
fill's points run to the cases' 15 s. --profile reduced keeps the case files' physics but samples fewer frequencies and shorter runs
for the particle cases (PROFILES below) so that the whole set fits in about an hour on 2 cores;
--profile quick is the README's main job (a few minutes: lumped, 200mV, no 512 fill). --profile
full runs the case files as they are. --ranks N runs each sweep under mpirun -np N.
"""
import argparse
import math

import h5py
import numpy as np
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "apps"))
sys.path.insert(0, HERE)
import plot_sweep  # noqa: E402
from sweep_runner import run_sweep  # noqa: E402
import error_budget  # noqa: E402

CASES = ["undamped", "added_mass", "one_sphere", "spheres64", "spheres512", "one_sphere_fresh"]
LABELS = {"undamped": "undamped", "added_mass": "added mass", "one_sphere": "1 x 6.35 mm",
          "spheres64": "64 x 1.59 mm", "spheres512": "512 x 0.79 mm", "one_sphere_fresh": "1 x 6.35 mm, fresh"}
# Cases that are another case's file run another way: the single sphere also fresh, from the
# steady start and from rest (and thrown where those disagree), the paper's own processing.
VARIANTS = {"one_sphere_fresh": ("one_sphere", {"sweep/mode": "fresh"})}
# The paper's figures: 4 and 6 compare the undamped, added-mass and one-sphere beams; 5 and 7
# the three dampers.
FIGURES = {"fig4": ("200mV", ["undamped", "added_mass", "one_sphere"]),
           "fig5": ("200mV", ["one_sphere", "spheres64", "spheres512"]),
           "fig6": ("400mV", ["undamped", "added_mass", "one_sphere"]),
           "fig7": ("400mV", ["one_sphere", "spheres64", "spheres512"]),
           "branches200": ("200mV", ["one_sphere_fresh"]),
           "branches400": ("400mV", ["one_sphere_fresh"])}
# Settings per particle case and profile (the structure-only cases keep the case file's
# settings: they cost well under a second a point). The damped curves peak where the fill stops
# riding along as added mass (~1 g at the cavity, near the added-mass resonance 37.5 Hz,
# half-power width 0.15 Hz); the sweep refines its own grid there and at jumps
# (coupling/sweep_refinement.h), so the grids are coarse. `both` continues up and down as the
# test's increasing and decreasing sweeps did; the 512 fill (~90 s of wall per simulated second)
# runs fresh from the steady start only, 5 points over 37-38 Hz without refinement, 6 s at most
# per point (its points stop unconverged with their error bars as they are; ~27 min per level
# on 2 ranks), at 0.45 us: at the paper's 0.5 us its fastest possible contact at 400mV gets
# fewer than 3 steps, which pdamp refuses.
PROFILES = {"full": {},
            "reduced": {"one_sphere": {"sweep/frequencies": "34, 35, 36, 36.5, 37:38:0.2, 38.5, 39, 40, 42",
                                       "sweep/mode": "both"},
                        "spheres64": {"sweep/frequencies": "36, 36.5, 37:38:0.2, 38.5, 39", "sweep/mode": "both"},
                        "spheres512": {"sweep/frequencies": "37:38:0.25", "sweep/starts": "steady",
                                       "sweep/refine_rounds": "0", "time/max": "6", "time/dt": "4.5e-7"},
                        "one_sphere_fresh": {"sweep/frequencies": "36, 36.5, 37:38:0.2, 38.5, 39"}},
            # The converged set: the reduced grids, every damped curve at the answer-aimed step
            # (time/dt = auto, coupling/answer_error.h) with the fill rigid where auto takes it;
            # the 512 fill's points run to the cases' 15 s like the others.
            "converged": {"one_sphere": {"sweep/frequencies": "34, 35, 36, 36.5, 37:38:0.2, 38.5, 39, 40, 42",
                                         "sweep/mode": "both", "time/dt": "auto"},
                          "spheres64": {"sweep/frequencies": "36, 36.5, 37:38:0.2, 38.5, 39", "sweep/mode": "both",
                                        "time/dt": "auto"},
                          "spheres512": {"sweep/frequencies": "37:38:0.25", "sweep/starts": "steady",
                                         "sweep/refine_rounds": "0", "time/dt": "auto"},
                          "one_sphere_fresh": {"sweep/frequencies": "36, 36.5, 37:38:0.2, 38.5, 39",
                                               "time/dt": "auto"}},
            "quick": {"one_sphere": {"sweep/frequencies": "35, 36.5, 37:38:0.25, 39, 40", "sweep/starts": "steady",
                                     "sweep/refine_rounds": "1", "time/max": "6"},
                      "spheres64": {"sweep/frequencies": "36.5, 37.25, 37.5, 37.75, 38.5", "sweep/starts": "steady",
                                    "sweep/refine_rounds": "1", "time/max": "4"},
                      "spheres512": {"sweep/frequencies": "37.5", "sweep/starts": "steady", "sweep/refine_rounds": "0",
                                     "time/max": "2", "time/dt": "4.5e-7"}}}


# The modal models keep the fewest modes whose receptance is within structure/modes_tolerance
# (fem/modal_truncation.h); the sweep file records K and its predicted error (sweep/modes/).
MODEL_SETTINGS = {"eb-modal": ["structure/modes=auto"], "solid-modal": ["structure/modes=auto"]}


# The bouncing fill is chaotic: one frequency point can move tens of per cent, so the curves are
# also compared by their mean amplitude over the band around the resonances.
BAND = (37.0, 38.0)


def inverse_square_interpolant(f, a, x):
    """The amplitude at x from the points (f, a), interpolating 1 / a^2 by the parabola through
    the interval's two points and the nearer next one. For a linear resonance 1 / |H|^2 =
    (1 - r^2)^2 + (2 zeta r)^2 is a quadratic in r^2, so this is all but exact where linear
    interpolation of a is not: on the undamped curve of the set (linear, its band mean known in
    closed form) linear interpolation is 3 % high on the refined grid and 12 % high on the
    earlier 0.2 Hz grid, this within 0.05 % on both; the added-mass curve's two grids agree to
    0.04 % this way and differ by 11 % linearly (docs/olson2003/README.md).
    None where a parabola turns negative (scattered points), for the caller to fall back."""
    f, a = np.asarray(f, float), np.asarray(a, float)
    g = 1.0 / a ** 2
    j = np.clip(np.searchsorted(f, x), 1, len(f) - 1)
    left, right = np.clip(j - 2, 0, len(f) - 1), np.clip(j + 1, 0, len(f) - 1)
    use_left = (j + 1 > len(f) - 1) | ((j - 2 >= 0) & (np.abs(f[left] - x) < np.abs(f[right] - x)))
    third = np.where(use_left, left, right)
    if len(f) < 3:
        return None
    nodes = [j - 1, j, third]
    value = np.zeros_like(x)
    for k in range(3):
        others = [nodes[m] for m in range(3) if m != k]
        basis = np.ones_like(x)
        for o in others:
            basis *= (x - f[o]) / (f[nodes[k]] - f[o])
        value += g[nodes[k]] * basis
    if np.any(value <= 0):
        return None
    return 1.0 / np.sqrt(value)


def band_mean(f, a, se=None):
    """The band mean and its standard error: the mean over BAND of the inverse-square
    interpolant (linear interpolation where that fails), its standard error propagated from the
    points' (independent points) through the derivative of the mean by each amplitude. The
    frequencies are one curve's: increasing and distinct."""
    lo, hi = BAND
    f, a = np.asarray(f, float), np.asarray(a, float)
    if f[0] > lo or f[-1] < hi:
        return float("nan"), float("nan")
    x = np.linspace(lo, hi, 2001)

    def mean(amplitudes):
        y = inverse_square_interpolant(f, amplitudes, x)
        if y is None:
            y = np.interp(x, f, amplitudes)
        return np.trapz(y, x) / (hi - lo)

    value = mean(a)
    se = np.zeros(len(a)) if se is None else np.asarray(se, float)
    slopes = np.zeros(len(a))
    for i in range(len(a)):
        step = 1e-6 * a[i]
        shifted = a.copy()
        shifted[i] += step
        slopes[i] = (mean(shifted) - value) / step
    return float(value), float(np.sqrt(slopes ** 2 @ se ** 2))


def curve_selection(data, direction, start):
    """The points of one curve of plot_sweep.curves() in the file's order."""
    sel = data["direction"] == direction
    if start is not None:
        sel = sel & (data.get("start", np.zeros_like(data["direction"])) == start)
    return sel


def step_checks(path, sel):
    """The step checks of the curve whose points `sel` selects: [(peak?, relative difference,
    its standard error, frequency)], peak first; empty for a file without them."""
    with h5py.File(path, "r") as f:
        if "sweep/step_check" not in f:
            return []
        g = f["sweep/step_check"]
        point, peak = np.array(g["point"]), np.array(g["peak"])
        rel, d, dse = np.array(g["relative_difference"]), np.array(g["difference"]), np.array(g["difference_stderr"])
        freq, full = np.array(g["frequency"]), np.array(g["tip_amplitude_full"])
    out = [(bool(peak[i]), float(rel[i]), float(dse[i] / full[i].mean()), float(freq[i]))
           for i in range(len(point)) if sel[point[i]]]
    return sorted(out, key=lambda c: not c[0])


def step_check_cell(checks):
    """The table's step-check cell: `peak; flank` changes in per cent +- s.e., '-' without."""
    if not checks:
        return "-"
    return "; ".join(f"{'peak' if p else 'flank'} {100 * r:+.2f} +- {100 * e:.2f} % ({f:.2f} Hz)"
                     for p, r, e, f in checks)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--models", default="lumped,eb-modal", help="comma-separated structure models")
    parser.add_argument("--profile", default="reduced", choices=sorted(PROFILES), help="points and run lengths")
    parser.add_argument("--levels", default="200mV,400mV", help="comma-separated drive levels")
    parser.add_argument("--no-run", action="store_true",
                        help="only redraw the figures and table from the sweeps already in --out")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks per sweep")
    parser.add_argument("--cases", default=",".join(CASES), help="comma-separated subset of the cases")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "olson2003"))
    parser.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    parser.add_argument("--before", default="",
                        help="a directory of earlier sweeps (same layout): also write before_after.md, how far each "
                             "curve's peak and band mean moved")
    parser.add_argument("--check-step", action="store_true",
                        help="run the damped sweeps with --check-step: the table gets each curve's step check")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="extra pdamp setting for every sweep, after the profile's (e.g. time/max=4)")
    args = parser.parse_args(argv)
    models = [m for m in args.models.split(",") if m]
    cases = [c for c in args.cases.split(",") if c]
    levels = [v for v in args.levels.split(",") if v]
    for v in levels:
        if v not in ("200mV", "400mV"):
            print(f"validate_olson2003.py: error: --levels {v}: not 200mV or 400mV", file=sys.stderr)
            return 2
    for kv in args.set:
        if "=" not in kv:
            print(f"validate_olson2003.py: error: --set {kv}: not KEY=VALUE", file=sys.stderr)
            return 2
    for c in cases:
        if c not in CASES:
            print(f"validate_olson2003.py: error: --cases {c}: not one of {', '.join(CASES)}", file=sys.stderr)
            return 2
    os.makedirs(args.out, exist_ok=True)

    rows, budgets, commands, total = [], [], [], time.time()
    for model in models:
        os.makedirs(os.path.join(args.out, model), exist_ok=True)
        for level in levels:
            for case in cases:
                name = f"{case}_{level}"
                base, variant = VARIANTS.get(case, (case, {}))
                settings = [f"structure/model={model}"] + MODEL_SETTINGS.get(model, [])
                settings += [f"{k}={v}" for k, v in variant.items()]
                settings += [f"{k}={v}" for k, v in PROFILES[args.profile].get(case, {}).items()]
                settings += args.set
                output = os.path.join(args.out, model, name + ".h5")
                case_file = os.path.join(ROOT, "apps", "cases", "olson2003", f"{base}_{level}.prm")
                if args.no_run:
                    if not os.path.isfile(output):
                        continue
                    wall, cmd = float("nan"), "(not rerun) " + output
                else:
                    damped = case not in ("undamped", "added_mass")
                    options = ["--check-step"] if args.check_step and damped else []
                    wall, cmd = run_sweep(args.pdamp, case_file, output, settings, args.ranks, options)
                commands.append(cmd)
                print(f"{model:9s} {name:18s} {wall:8.1f} s", flush=True)
                data = plot_sweep.read_sweep(output)
                accel = plot_sweep.curves(data, True)
                for c, (suffix, f, a, conv, d, se, st) in enumerate(plot_sweep.curves(data)):
                    fp, ap, ape, bracket = plot_sweep.peak_with_error(f, a, se)
                    band, band_se = band_mean(f, a, se)
                    sel = curve_selection(data, d, st)
                    bouncing = int(np.sum(data["regime"][sel] == 2)) if "regime" in data else 0
                    # sweep/fill_model_codes: 2 rigid (files written before the entry have none)
                    rigid = int(np.sum(data["fill_model"][sel] == 2)) if "fill_model" in data else 0
                    rows.append(dict(model=model, level=level, case=case, curve=LABELS[case] + suffix, f=fp, a=ap,
                                     a_se=ape, bracket=bracket, accel=float(np.max(accel[c][2])), band=band,
                                     band_se=band_se, n=len(f), conv=int(conv.sum()), bouncing=bouncing, rigid=rigid,
                                     sim=float(data["simulated_time"][sel].mean()), thrown=st == 2,
                                     wall=float(data["wall_time"][sel].sum()), checks=step_checks(output, sel),
                                     path=output))
                    if case not in ("undamped", "added_mass") and st != 2:
                        budgets.append((rows[-1], error_budget.curve_budget(rows[-1], data, sel)))
        for fig, (level, members) in FIGURES.items():
            entries = [(os.path.join(args.out, model, f"{c}_{level}.h5"), LABELS[c]) for c in members
                       if c in cases and os.path.isfile(os.path.join(args.out, model, f"{c}_{level}.h5"))]
            if entries and level in levels:
                title = (f"Olson (2003) {fig.replace('fig', 'Fig. ')} ({level}), pdamp {model}" if fig.startswith("fig")
                         else f"Branches of the single sphere ({level}): fresh points by start, pdamp {model}")
                plot_sweep.plot(entries, os.path.join(args.out, f"{fig}_{model}.png"), title, paper_processing=True,
                                zoom=BAND)

    with open(os.path.join(args.out, "table.md"), "w") as t:
        t.write(f"| model | level | curve | resonance [Hz] +- bracket | peak [mm] +- s.e. | accelerometer peak [mm] | "
                f"peak attenuation vs undamped | mean {BAND[0]:g}-{BAND[1]:g} Hz [mm] +- s.e. | band-mean attenuation "
                "vs added mass | points (steady, bouncing, rigid) | simulated s/point | wall s (sum of points) | "
                "step check: half - full step [%] +- s.e. |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            ref = [u for u in rows if u["model"] == r["model"] and u["level"] == r["level"] and u["case"] == "undamped"]
            att = "-"
            # A thrown start runs only where the steady start and rest disagree: its few points
            # are a branch's, not a curve, and have no peak to compare.
            if r["thrown"]:
                att = "(points where the other starts disagree)"
            elif ref:
                ratio = ref[0]["a"] / r["a"]
                # Independent points: the ratio's relative error is that of the two peaks, in quadrature.
                err = ratio * math.hypot(ref[0]["a_se"] / ref[0]["a"], r["a_se"] / r["a"])
                att = f"{ratio:.3f} +- {err:.3f} x ({20 * math.log10(ratio):.2f} dB)"
                # A peak bracketed wider than the half-power width (0.15 Hz) is the grid's, not
                # the curve's: its true peak lies at or above it.
                if r["bracket"] == r["bracket"] and r["bracket"] > 0.1:
                    att += ", an upper bound (the peak is a grid point)"
            mass = [u for u in rows if u["model"] == r["model"] and u["level"] == r["level"] and u["case"] == "added_mass"]
            batt = f"{mass[0]['band'] / r['band']:.3f} x" if mass and r["band"] == r["band"] else "-"
            bracket = f"{r['bracket']:.3f}" if r["bracket"] == r["bracket"] else "grid end"
            t.write(f"| {r['model']} | {r['level']} | {r['curve']} | {r['f']:.3f} +- {bracket} | {1e3 * r['a']:.4f} +- "
                    f"{1e3 * r['a_se']:.2g} | {1e3 * r['accel']:.4f} | {att} | {1e3 * r['band']:.4f} +- "
                    f"{1e3 * r['band_se']:.2g} | {batt} | {r['n']} ({r['conv']}, {r['bouncing']}, {r['rigid']}) | {r['sim']:.2f} | "
                    f"{r['wall']:.0f} | {step_check_cell(r['checks'])} |\n")
        if args.no_run:
            t.write("\nRedrawn from the sweeps already in the folder (--no-run): their commands and wall times are "
                    "those of the runs that made them (the folder's README).\n\nSweeps:\n\n")
        else:
            t.write(f"\nProfile `{args.profile}`, {args.ranks} rank(s). Total wall time {time.time() - total:.0f} s on "
                    f"{os.cpu_count()} cores.\n\nCommands:\n\n")
        for c in commands:
            t.write(f"    {c}\n")
    print(open(os.path.join(args.out, "table.md")).read())
    if budgets:
        error_budget.write([r for r, _ in budgets], [b for _, b in budgets], os.path.join(args.out, "budget.md"))
        print(open(os.path.join(args.out, "budget.md")).read())
    if args.before:
        write_before_after(args, rows)
    return 0


def write_before_after(args, rows):
    """before_after.md: each curve's peak and band mean against the same curve in --before, or,
    where the earlier set has no such curve (it ran fresh points where this one continues up and
    down), against its first curve."""
    with open(os.path.join(args.out, "before_after.md"), "w") as t:
        t.write(f"| model | level | curve | earlier curve | peak before [mm] | peak now [mm] +- s.e. | moved | band mean "
                f"before [mm] | band mean now [mm] +- s.e. | moved |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            path = os.path.join(args.before, r["model"], f"{r['case']}_{r['level']}.h5")
            if not os.path.isfile(path):
                continue
            earlier = plot_sweep.curves(plot_sweep.read_sweep(path))
            same = [c for c in earlier if LABELS[r["case"]] + c[0] == r["curve"]]
            suffix, f, a, _, _, se, _ = (same or earlier)[0]
            _, ap = plot_sweep.peak(f, a)
            band, _ = band_mean(f, a, se)
            moved_band = f"{100 * (r['band'] / band - 1):+.1f} %" if band == band and r["band"] == r["band"] else "-"
            t.write(f"| {r['model']} | {r['level']} | {r['curve']} | {LABELS[r['case']] + suffix} | {1e3 * ap:.4f} | "
                    f"{1e3 * r['a']:.4f} +- {1e3 * r['a_se']:.2g} | {100 * (r['a'] / ap - 1):+.1f} % | {1e3 * band:.4f} | "
                    f"{1e3 * r['band']:.4f} +- {1e3 * r['band_se']:.2g} | {moved_band} |\n")
        t.write("\nBefore: the set of the earlier stopping rule and fixed grids (git history of docs/olson2003/set); "
                "its peak is its curve's largest point, both band means by the same interpolation (band_mean)\n")
    print(open(os.path.join(args.out, "before_after.md")).read())


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
