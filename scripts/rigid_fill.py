#!/usr/bin/python3
"""The rigid fill against the simulated one below lift-off: the threshold of `particles/model = auto`.

For each fill of the paper (1, 64 and 512 spheres) the tip amplitude of a coupled point with the
fill simulated (DEM, from the linear steady state; two seeds where JOBS says) is compared with the same point
with the fill rigid (`particles/model = rigid`: its mass carried at the cavity centre through the
structure the DEM fill acts on, fem/carried_body.h), at a drive force set so that the cavity's
peak acceleration predicted with the fill rigid (`rigid_gamma`) is each of the Gammas of JOBS, on a resonance
flank and near the loaded resonance. Where the DEM fill rides along the two must agree to within
the DEM point's own error; the threshold is the largest Gamma below which they do, for every fill,
well inside the points' tolerance (steady/tolerance, 2 % standard error).

Writes OUT/rigid_fill.json, OUT/table.md and OUT/rigid_fill.png.
Run: scripts/rigid_fill.py --pdamp build/apps/pdamp --out docs/rigid-fill [--jobs 2] [--quick | --no-run]
     scripts/rigid_fill.py --set-savings docs/olson2003/set   (what auto saves on the validation set)
"""
import argparse
import concurrent.futures
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sa import common  # noqa: E402

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")
FILLS = [("one_sphere_200mV", "1 x 6.35 mm"), ("spheres64_200mV", "64 x 1.59 mm"), ("spheres512_200mV", "512 x 0.79 mm")]
# A flank and the loaded first resonance (37.54 Hz lumped and eb-modal), where the tip is most
# sensitive to the fill's mass: d ln X / d ln m is about 0.1 at 36 Hz and 8 at the peak.
FLANK, PEAK = 36.0, 37.54
# (case, structure, frequency, Gammas, seeds, drive time [s], cycles per batch). Every point
# starts steady (for a riding fill that is the rigid fill's state, its answer) and runs a fixed
# drive time, long enough for 10 batches in its last 3/4: a DEM point of the 64 fill costs ~30 s
# for 4 s, of the 512 fill ~100 s a second on this machine's cores.
GAMMAS = [0.1, 0.3, 0.5, 0.7, 0.85, 0.95]
JOBS = [
    ("one_sphere_200mV", "lumped", FLANK, GAMMAS, [1], 4.0, 10),
    ("one_sphere_200mV", "lumped", PEAK, GAMMAS, [1], 4.0, 10),
    ("spheres64_200mV", "lumped", FLANK, GAMMAS, [1], 4.0, 10),
    ("spheres64_200mV", "lumped", PEAK, GAMMAS, [1, 2], 4.0, 10),
    ("spheres64_200mV", "eb-modal", PEAK, [0.3, 0.7, 0.95], [1], 4.0, 10),
    ("spheres512_200mV", "lumped", PEAK, [0.3, 0.7, 0.95], [1], 2.0, 2),
]
QUICK_JOBS = [("spheres64_200mV", "lumped", FLANK, [0.1, 0.5], [1], 0.5, 2)]
RIGID_BELOW = 0.9  # the default threshold (dem/parameters.h) on the level a start reaches, drawn on the chart
UNIT_FORCE = 1e-3  # [N]: the rigid fill's response is linear, so Gamma scales with the force


def run(pdamp, case, sets, command="run"):
    return common.pdamp_json(pdamp, [command, os.path.join(CASES, case + ".prm")] + common.sets(sets))


def point_sets(model, frequency, force, structure, extra=None):
    s = {"structure/model": structure, "drive/frequency": frequency, "drive/level": "force",
         "drive/force": "%.9g" % force, "particles/model": model, "time/start": "steady"}
    s.update(extra or {})
    return s


def measure(pdamp, case, structure, frequency, gamma, seeds, drive_time, batch_cycles):
    """One row: the rigid point and the DEM points at the force that gives `gamma`."""
    unit = run(pdamp, case, point_sets("rigid", frequency, UNIT_FORCE, structure))
    force = UNIT_FORCE * gamma / unit["rigid_gamma"]
    rigid = run(pdamp, case, point_sets("rigid", frequency, force, structure))
    row = {"case": case, "structure": structure, "frequency_hz": frequency, "gamma_target": gamma,
           "force_n": force, "rigid_gamma": rigid["rigid_gamma"], "drive_time_s": drive_time,
           "batch_cycles": batch_cycles,
           "rigid": {"tip_amplitude_m": rigid["tip_amplitude_m"], "wall_s": rigid["wall_time_s"]}, "dem": []}
    for seed in seeds:
        extra = {"particles/seed": seed}
        extra.update({"time/min": drive_time, "time/max": drive_time, "steady/batch_cycles": batch_cycles})
        d = run(pdamp, case, point_sets("dem", frequency, force, structure, extra))
        omega = 2 * math.pi * frequency
        row["dem"].append({"seed": seed, "tip_amplitude_m": d["tip_amplitude_m"],
                           "tip_amplitude_stderr_m": d["tip_amplitude_stderr_m"],
                           "gamma": d["tip_amplitude_accel_m"] * omega ** 2 / 9.81,
                           "regime": d["regime"], "wall_s": d["wall_time_s"], "settle_s": d["settle_time_s"],
                           "simulated_s": d["simulated_time_s"], "converged": d["converged"]})
        print("%s %s %.2f Hz Gamma %.2f seed %d: %.0f s" % (case, structure, frequency, gamma, seed, d["wall_time_s"]),
              flush=True)
    return row


def difference(row):
    """(DEM - rigid) / rigid over the seeds, and its standard error: each seed's batch error and,
    with two seeds, their spread (the larger of the two, as a bed's error omits the bed-to-bed part)."""
    a = [d["tip_amplitude_m"] for d in row["dem"]]
    x = row["rigid"]["tip_amplitude_m"]
    mean = sum(a) / len(a)
    # A point whose batches cannot give an error (too few) reports none: NaN, shown as such.
    batch = math.sqrt(sum((d["tip_amplitude_stderr_m"] if d["tip_amplitude_stderr_m"] is not None else math.nan) ** 2
                          for d in row["dem"])) / len(a)
    spread = abs(a[0] - a[1]) / 2 if len(a) == 2 else 0.0
    return (mean - x) / x, max(batch, spread) / x


def write_outputs(rows, out):
    common.write_json(os.path.join(out, "rigid_fill.json"), rows)
    table = []
    for r in rows:
        d, e = difference(r)
        table.append([r["case"].replace("_200mV", ""), r["structure"], "%.2f" % r["frequency_hz"],
                      "%.3f" % r["rigid_gamma"], "%.3f" % (sum(x["gamma"] for x in r["dem"]) / len(r["dem"])),
                      ", ".join(sorted(set(x["regime"] for x in r["dem"]))),
                      "%+.3f +- %.3f" % (100 * d, 100 * e),
                      "%.0f" % (sum(x["wall_s"] for x in r["dem"]) / len(r["dem"]) / max(r["rigid"]["wall_s"], 1e-3))])
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(common.markdown_table(["fill", "model", "f [Hz]", "rigid Gamma", "DEM Gamma", "DEM regime",
                                       "(DEM - rigid) / rigid [%]", "cost DEM / rigid"], table))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, f in zip(axes, (FLANK, PEAK)):
        for (case, label), marker in zip(FILLS, "osd"):
            for structure, style in (("lumped", "-"), ("eb-modal", "--")):
                pts = [r for r in rows if r["case"] == case and r["structure"] == structure and r["frequency_hz"] == f]
                if not pts:
                    continue
                g = [r["rigid_gamma"] for r in pts]
                de = [difference(r) for r in pts]
                ax.errorbar(g, [100 * d for d, _ in de], yerr=[200 * e for _, e in de], marker=marker, ls=style,
                            capsize=3, label="%s, %s" % (label, structure))
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel("cavity peak acceleration with the fill rigid, Gamma [g]")
        ax.set_title("%.2f Hz" % f)
        ax.grid(alpha=0.3)
        for level, what in ((RIGID_BELOW, "steady start"), (RIGID_BELOW / 2, "from rest")):
            ax.axvline(level, color="grey", ls=":", lw=1)
            ax.text(level, 0.98, " rigid below, %s" % what, va="top", fontsize=8, color="grey",
                    transform=ax.get_xaxis_transform())
    axes[0].set_ylabel("tip amplitude, (DEM - rigid) / rigid [%] (+-2 s.e.)")
    axes[1].legend(fontsize=8, loc="lower right")
    common.save_figure(fig, out, "rigid_fill.png", plt)


def set_savings(pdamp, set_dir):
    """What `auto` would have carried rigid in a committed validation set (DIR/<model>/<case>.h5,
    every point simulated): per damped curve file, the points whose start keeps the cavity's
    acceleration with the fill rigid (`rigid_gamma` of a rigid sweep at the same frequencies)
    below RIGID_BELOW, as coupling/damped_structure.h judges it (the steady level from the steady
    start and after a point carried rigid, twice it from rest and after a simulated one), leaving
    out thrown starts, points that bounced and continuations of them (auto simulates a
    continuation whose fill bounces on), and the share of the set's point wall time they took. An
    estimate: a continued point is taken to continue the nearest earlier point of its direction
    (the refinement rounds' points continue a neighbour)."""
    import h5py
    rows = []
    for model in sorted(os.listdir(set_dir)):
        if not os.path.isdir(os.path.join(set_dir, model)):
            continue
        for name in sorted(os.listdir(os.path.join(set_dir, model))):
            case = name[:-3]
            base = case.replace("_fresh", "")
            if not name.endswith(".h5") or not base.startswith(("one_sphere", "spheres")):
                continue
            with h5py.File(os.path.join(set_dir, model, name), "r") as f:
                s = f["sweep"]
                freq, wall = s["frequency"][()], s["wall_time"][()]
                start, regime, direction = s["start"][()], s["regime"][()], s["direction"][()]
            distinct = sorted(set(float(x) for x in freq))
            r = run(pdamp, base, {"structure/model": model, "particles/model": "rigid", "sweep/mode": "fresh",
                                  "sweep/starts": "steady", "sweep/refine_rounds": 0,
                                  "sweep/frequencies": ",".join("%.12g" % x for x in distinct)}, command="sweep")
            at = list(zip(r["frequency_hz"], r["rigid_gamma"]))

            def gamma(x):  # the sweep's frequency nearest x (the list was printed to 12 digits)
                return min(at, key=lambda fg: abs(fg[0] - x))[1]

            rigid = []
            for i, x in enumerate(freq):
                g, reach = gamma(float(x)), 2.0  # PointStart codes: 0 steady, 1 rest, 2 thrown, 3 continued
                if start[i] == 0:
                    reach = 1.0
                elif start[i] == 3:
                    before = [j for j in range(i) if direction[j] == direction[i]]
                    j = min(before, key=lambda j: abs(freq[j] - x)) if before else None
                    if j is not None and regime[j] == 2:
                        reach = float("inf")  # continues a bouncing fill
                    elif j is None or rigid[j]:
                        reach = 1.0
                rigid.append(start[i] != 2 and regime[i] != 2 and reach * g < RIGID_BELOW)
            saved = sum(w for w, k in zip(wall, rigid) if k)
            rows.append([model, case, len(freq), sum(rigid), "%.0f" % wall.sum(), "%.0f" % saved,
                         "%.0f %%" % (100 * saved / wall.sum())])
    print(common.markdown_table(["model", "curve file", "points", "auto: rigid", "point wall [s]",
                                 "of which rigid under auto [s]", "share"], rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pdamp", default=os.path.join(common.ROOT, "build", "apps", "pdamp"))
    ap.add_argument("--out", default=os.path.join(common.ROOT, "docs", "rigid-fill"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-run", action="store_true", help="redraw the table and chart from OUT/rigid_fill.json")
    ap.add_argument("--set-savings", metavar="SET_DIR",
                    help="instead: what auto would carry rigid in a validation set (e.g. docs/olson2003/set)")
    ap.add_argument("--quick", action="store_true", help="the 64 fill at two levels, 0.5 s points (a smoke test)")
    a = ap.parse_args()
    if a.set_savings:
        set_savings(a.pdamp, a.set_savings)
        return
    os.makedirs(a.out, exist_ok=True)
    if a.no_run:
        with open(os.path.join(a.out, "rigid_fill.json")) as f:
            write_outputs(json.load(f), a.out)
        return
    jobs = [(case, s, f, g, seeds, time, batch) for case, s, f, gammas, seeds, time, batch in
            (QUICK_JOBS if a.quick else JOBS) for g in gammas]
    # The costliest first, so that two workers finish together.
    jobs.sort(key=lambda j: (j[0] != "spheres512_200mV", j[0] != "spheres64_200mV"))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = list(pool.map(lambda j: measure(a.pdamp, *j), jobs))
    write_outputs(rows, a.out)
    print(open(os.path.join(a.out, "table.md")).read())


if __name__ == "__main__":
    main()
