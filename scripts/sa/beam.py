"""Chart (c): the coupled beam's tip response against the structure model and against dt.

(c1) Structure models, the undamped 200mV case (apps/cases/olson2003/undamped_200mV.prm, 0.5 s
of drive per point from the linear steady state): the band mean and the peak of the tip
amplitude over the first resonance (36-40 Hz) and, where the model has it, the second (230-250
Hz), for lumped, eb-modal K = 1, 2, 4, 8, eb with 10 and 20 elements and (full run) solid-modal
K = 1, 2, 4, 8 (vertical-bending modes), each against eb with 40 elements (--quick: against its
eb-modal K = 8); cost is the wall time of the sweep command (model build included).
(c2) dt, the 64-sphere damper at 400mV on the lumped model: the band mean over 36-40 Hz of a
fixed drive time per point, for N fills (particles/seed = 1..N), as an ensemble mean with its
standard error, against the finest dt's.
"""
import os
import subprocess
import time

import numpy as np

from . import common

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")
BANDS = {"mode 1": "36:40:0.1", "mode 2": "230:250:0.5"}
# eb, 40 elements: its stable step is 0.36 us, so it steps at 0.25 us (~8 s a point). --quick
# takes eb-modal K = 8 of the 40-element beam instead (its 9th mode is at 3.6 kHz).
REFERENCE = ("eb 40 elements", {"structure/model": "eb", "beam/elements": 40, "time/dt": 2.5e-7})
QUICK_REFERENCE = ("eb-modal K=8, 40 elements", {"structure/model": "eb-modal", "beam/elements": 40,
                                                  "structure/modes": 8})
# Structure-only points start in their linear steady state (time/start = steady), so 0.5 s of
# drive measures the steady amplitude; the models differ in their response, not in a transient.
MODEL_RUN = {"time/min": 0.5, "time/max": 0.5}


def model_plan(quick):
    models = [("lumped", {"structure/model": "lumped"})]
    for k in ([1, 2] if quick else [1, 2, 4, 8]):
        models.append(("eb-modal K=%d" % k, {"structure/model": "eb-modal", "structure/modes": k}))
    for n in ([10] if quick else [10, 20]):
        models.append(("eb %d elements" % n, {"structure/model": "eb", "beam/elements": n}))
    if not quick:
        for k in [1, 2, 4, 8]:
            models.append(("solid-modal K=%d" % k, {"structure/model": "solid-modal", "structure/modes": k,
                                                    "structure/mode_selection": "vertical-bending"}))
    return models


def timed_sweep(pdamp, case, settings):
    start = time.time()
    cmd = [pdamp, "sweep", os.path.join(CASES, case + ".prm")] + common.sets(settings) + ["--json", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    return common.json_line(done.stdout), time.time() - start


def band_numbers(r):
    a = np.array(r["tip_amplitude_m"])
    return {"band_mean_m": float(a.mean()), "peak_m": float(a.max()),
            "peak_hz": float(r["frequency_hz"][int(np.argmax(a))])}


def run(pdamp, quick):
    rows = []
    # (c1) models
    for band, grid in BANDS.items():
        g = grid if not quick else grid.rsplit(":", 1)[0] + ":" + str(float(grid.rsplit(":", 1)[1]) * 5)
        reference = QUICK_REFERENCE if quick else REFERENCE
        for k, (name, settings) in enumerate([reference] + model_plan(quick)):
            if band == "mode 2" and name == "lumped":
                continue  # one mode: nothing to say about the second
            r, wall = timed_sweep(pdamp, "undamped_200mV", dict(settings, **MODEL_RUN, **{"sweep/frequencies": g}))
            rows.append(dict({"part": "models", "band": band, "model": name, "wall_s": wall, "reference": k == 0},
                             **band_numbers(r)))
    # (c2) dt, damped
    # --quick: 0.5 s of drive and at most 0.3 s of settling (the fill may not be fully at rest).
    dts = [5e-7, 2.5e-7] if quick else [5e-7, 2.5e-7, 1.25e-7]
    seeds = range(1, 3 if quick else 5)
    drive = 0.5 if quick else 2.0
    settle = {"time/settle_max": 0.3} if quick else {}
    for dt in dts:
        for seed in seeds:
            r, wall = timed_sweep(pdamp, "spheres64_400mV", dict(settle, **{
                "structure/model": "lumped", "sweep/frequencies": "36:40:1", "time/dt": repr(dt),
                "time/min": drive, "time/max": drive, "particles/seed": seed}))
            rows.append(dict({"part": "dt", "dt_s": dt, "seed": seed, "drive_s": drive, "wall_s": wall,
                              "predicted_dt_error": r["predicted_dt_error"]}, **band_numbers(r)))
    return rows


def models_summary(rows, band):
    mine = [r for r in rows if r["part"] == "models" and r["band"] == band]
    ref = [r for r in mine if r["reference"]][0]
    out = []
    for r in mine:
        if r["reference"]:
            continue
        out.append((r, abs(r["band_mean_m"] / ref["band_mean_m"] - 1.0), abs(r["peak_m"] / ref["peak_m"] - 1.0),
                    r["peak_hz"] - ref["peak_hz"]))
    return ref, out


def dt_summary(rows):
    mine = [r for r in rows if r["part"] == "dt"]
    dts = sorted({r["dt_s"] for r in mine})
    stats = {dt: common.mean_stderr([r["band_mean_m"] for r in mine if r["dt_s"] == dt]) for dt in dts}
    wall = {dt: float(np.mean([r["wall_s"] for r in mine if r["dt_s"] == dt])) for dt in dts}
    pred = {dt: [r["predicted_dt_error"] for r in mine if r["dt_s"] == dt][0] for dt in dts}
    return dts, stats, wall, pred


def plot(rows, out_dir, plt):
    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    for ax, band in zip(axes[:2], BANDS):
        ref, out = models_summary(rows, band)
        for r, e_mean, e_peak, _ in out:
            ax.loglog(r["wall_s"], max(e_mean, 1e-6), "o", ms=6)
            ax.annotate(r["model"], (r["wall_s"], max(e_mean, 1e-6)), fontsize=7, xytext=(4, 2),
                        textcoords="offset points")
            ax.loglog(r["wall_s"], max(e_peak, 1e-6), "x", color="k", ms=5)
        ax.set_xlabel("wall time of the sweep [s]")
        ax.set_ylabel("relative error (o: band mean, x: peak)")
        ax.set_title("undamped 200mV, %s (%s Hz): against %s" % (band, BANDS[band], ref["model"]), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    ax = axes[2]
    dts, stats, wall, pred = dt_summary(rows)
    fine = min(dts)
    ref, ref_se = stats[fine]
    for dt in dts:
        if dt == fine:
            continue
        m, se = stats[dt]
        d = abs(m / ref - 1.0)
        ax.errorbar(wall[dt], max(d, 1e-5), yerr=np.hypot(se, ref_se) / ref, fmt="o", capsize=3)
        ax.annotate("dt %.3g us (predicted per-impact error %.0f %%)" % (dt * 1e6, 100 * pred[dt]),
                    (wall[dt], max(d, 1e-5)), fontsize=7, xytext=(4, 2), textcoords="offset points")
    n = len([r for r in rows if r["part"] == "dt" and r["dt_s"] == fine])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the 5-point sweep [s]")
    ax.set_ylabel("|band mean - finest dt's| / finest dt's (bars: combined s.e.)")
    ax.set_title("64 spheres, 400mV, lumped, 36-40 Hz: %d fills per dt; reference dt %.3g us" % (n, fine * 1e6),
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Coupled beam: tip response against the structure model and against dt")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "beam.png"), dpi=110)
    plt.close(fig)


def table(rows):
    text = ""
    for band in BANDS:
        ref, out = models_summary(rows, band)
        t = [[ref["model"] + " (reference)", "%.5g" % (ref["band_mean_m"] * 1e3), "%.5g" % (ref["peak_m"] * 1e3),
              "%.2f" % ref["peak_hz"], "-", "-", "%.1f" % ref["wall_s"]]]
        for r, e_mean, e_peak, df in out:
            t.append([r["model"], "%.5g" % (r["band_mean_m"] * 1e3), "%.5g" % (r["peak_m"] * 1e3), "%.2f" % r["peak_hz"],
                      "%.2g" % e_mean, "%.2g" % e_peak, "%.1f" % r["wall_s"]])
        text += "\nUndamped 200mV, %s (%s Hz):\n\n" % (band, BANDS[band])
        text += common.markdown_table(["model", "band mean [mm]", "peak [mm]", "peak at [Hz]", "band mean error",
                                       "peak error", "wall [s]"], t)
    dts, stats, wall, pred = dt_summary(rows)
    ref = stats[min(dts)][0]
    t = []
    for dt in dts:
        m, se = stats[dt]
        t.append(["%.3g" % (dt * 1e6), "%.0f %%" % (100 * pred[dt]), "%.5g +- %.2g" % (m * 1e3, se * 1e3),
                  "%+.2f %%" % (100 * (m / ref - 1.0)), "%.1f" % wall[dt]])
    text += "\n64 spheres, 400mV, lumped, 36:40:1 Hz, fixed drive time per point, fills particles/seed = 1..N:\n\n"
    text += common.markdown_table(["dt [us]", "predicted per-impact error", "band mean [mm]", "vs finest dt",
                                   "wall per sweep [s]"], t)
    return text
