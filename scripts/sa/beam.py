"""Chart (c): the coupled beam's tip response against the structure model and against dt.

(c1) Structure models, the undamped 200mV case (apps/cases/olson2003/undamped_200mV.prm, 0.5 s
of drive per point from the linear steady state): the band mean and the peak of the tip
amplitude over the first resonance (36-40 Hz) and, where the model has it, the second (230-250
Hz), for lumped, eb-modal K = 1, 2, 3, 4, 8, eb with 10 and 20 elements and (full run) solid-modal
K = 1, 2, 4, 8 (vertical-bending modes), each against eb with 40 elements (--quick: against its
eb-modal K = 8); cost is the wall time of the sweep command (model build included).
(c2) dt, the 64-sphere damper at 400mV on the lumped model: the band mean over 36-40 Hz of a
fixed drive time per point, for N fills (particles/seed = 1..N), as an ensemble mean with its
standard error, against the finest dt's; the automatic choices (K, dt) for these scenes are marked.
(c3) Run length, start and stopping rule, the 1-sphere damper at 200mV on the lumped model (cheap:
~0.35 s of wall time per simulated second and point), 36:40:1 Hz, fills particles/seed = 1..N:
fixed drive times from rest (`time/start = rest`, the beam rings up with its 0.2 % damping, time
constant ~2 s) and from the linear steady state (the default), and the steady-state rule from
rest (`steady/tolerance`: the batch means' standard error relative to the amplitude; time/min 2
s, time/max 30 s), each band mean against the longest fixed run from the steady state.
(c4) The full solid at one point (38 Hz, undamped 200mV, the Gmsh-free generated mesh at
refinement 0, its stable step 0.14 us), against solid-modal K = 1, 2, 4, 8 of the same mesh, all
from the linear steady state over the same drive time: what the modal reduction leaves out.
"""
import os
import subprocess
import time

import numpy as np

from . import common

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")
# The full run's grids: 21 points per band (the band mean is the same integral for every model,
# so a coarser grid costs half and compares as well; --quick takes 5 points).
BANDS = {"mode 1": "36:40:0.2", "mode 2": "230:250:1"}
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
    for k in ([1, 2] if quick else [1, 2, 3, 4, 8]):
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


def model_rows(pdamp, quick, models):
    """(c1) rows of `models` ((name, settings) pairs) in both bands; the reference first."""
    rows = []
    for band, grid in BANDS.items():
        lo, hi, _ = grid.split(":")
        g = grid if not quick else "%s:%s:%g" % (lo, hi, (float(hi) - float(lo)) / 4)
        for name, settings in models:
            if band == "mode 2" and name == "lumped":
                continue  # one mode: nothing to say about the second
            r, wall = timed_sweep(pdamp, "undamped_200mV", dict(settings, **MODEL_RUN, **{"sweep/frequencies": g}))
            rows.append(dict({"part": "models", "band": band, "model": name, "wall_s": wall,
                              "reference": name == (QUICK_REFERENCE if quick else REFERENCE)[0]}, **band_numbers(r)))
    return rows


def run(pdamp, quick):
    rows = model_rows(pdamp, quick, [QUICK_REFERENCE if quick else REFERENCE] + model_plan(quick))
    # (c2) dt, damped
    # --quick: 0.25 s of drive and at most 0.3 s of settling (the fill may not be fully at rest).
    dts = [5e-7, 2.5e-7] if quick else [5e-7, 2.5e-7, 1.25e-7]
    seeds = range(1, 3 if quick else 4)
    drive = 0.25 if quick else 1.0
    settle = {"time/settle_max": 0.3} if quick else {}
    for dt in dts:
        for seed in seeds:
            r, wall = timed_sweep(pdamp, "spheres64_400mV", dict(settle, **{
                "structure/model": "lumped", "sweep/frequencies": "36:40:1", "time/dt": repr(dt),
                "time/min": drive, "time/max": drive, "particles/seed": seed}))
            rows.append(dict({"part": "dt", "dt_s": dt, "seed": seed, "drive_s": drive, "wall_s": wall,
                              "predicted_dt_error": r["predicted_dt_error"]}, **band_numbers(r)))
    rows += run_length_rows(pdamp, quick)
    rows += solid_rows(pdamp, quick)
    rows += auto_rows(pdamp, quick)
    return rows


def auto_rows(pdamp, quick):
    """What the automatic choices pick for these scenes: K (eb-modal, structure/modes = auto over
    each band's grid) and the 64 damper's dt (time/dt = auto at 400mV over 36-40 Hz)."""
    rows = []
    for band, grid in BANDS.items():
        r, _ = timed_sweep(pdamp, "undamped_200mV", {"structure/model": "eb-modal", "structure/modes": "auto",
                                                     "sweep/frequencies": grid, "time/min": 0.01, "time/max": 0.01})
        rows.append({"part": "auto", "band": band, "modes": r["modes"],
                     "predicted_truncation_error": r["predicted_truncation_error"]})
    r, _ = timed_sweep(pdamp, "spheres64_400mV", {"structure/model": "lumped", "sweep/frequencies": "36:40:1",
                                                  "time/dt": "auto", "time/settle_max": 0.05, "time/min": 0.01,
                                                  "time/max": 0.01})
    rows.append({"part": "auto", "band": "dt", "dt_s": r["dt_s"], "predicted_dt_error": r["predicted_dt_error"]})
    return rows


# (c3): fixed drive times from rest and from the linear steady state, and the stopping rule's
# tolerances from rest; the longest fixed run from the steady state is the reference.
RUN_LENGTHS = {True: [1.0, 2.0, 4.0], False: [1.0, 2.0, 4.0, 8.0, 16.0]}
TOLERANCES = {True: [0.05, 0.02], False: [0.05, 0.02, 0.01, 0.005]}


def run_length_plan(quick):
    plan = []
    for start in ("rest", "steady"):
        for t in RUN_LENGTHS[quick]:
            plan.append(("%s, fixed %g s" % (start, t), {"time/start": start, "time/min": t, "time/max": t}))
    for tol in TOLERANCES[quick]:
        plan.append(("rest, steady/tolerance %g" % tol, {"time/start": "rest", "time/min": 2.0, "time/max": 30.0,
                                                         "steady/tolerance": tol}))
    return plan


def run_length_rows(pdamp, quick):
    rows = []
    base = {"structure/model": "lumped", "sweep/frequencies": "36:40:1"}
    for seed in range(1, 3 if quick else 5):
        for rule, settings in run_length_plan(quick):
            r, wall = timed_sweep(pdamp, "one_sphere_200mV", dict(base, **settings, **{"particles/seed": seed}))
            rows.append(dict({"part": "run length", "rule": rule, "seed": seed, "wall_s": wall,
                              "drive_s": float(np.mean(r["simulated_time_s"])),
                              "converged": int(sum(bool(c) for c in r["converged"]))}, **band_numbers(r)))
    return rows


# (c4): one point; the full solid's 0.08 s (three cycles) at 0.12 us is ~3 minutes, --quick 0.03 s.
def solid_rows(pdamp, quick):
    rows = []
    drive = 0.03 if quick else 0.08
    base = {"solid/refinement": 0, "drive/frequency": 38, "time/min": drive, "time/max": drive}
    plan = [("solid (full), dt 0.12 us", {"structure/model": "solid", "time/dt": 1.2e-7})]
    for k in ([1, 2] if quick else [1, 2, 4, 8]):
        plan.append(("solid-modal K=%d" % k, {"structure/model": "solid-modal", "structure/modes": k,
                                              "structure/mode_selection": "vertical-bending"}))
    for k, (name, settings) in enumerate(plan):
        start = time.time()
        r = common.pdamp_json(pdamp, ["run", os.path.join(CASES, "undamped_200mV.prm")] +
                              common.sets(dict(base, **settings)))
        rows.append({"part": "solid", "model": name, "reference": k == 0, "wall_s": time.time() - start,
                     "tip_amplitude_m": r["tip_amplitude_m"], "tip_phase_rad": r["tip_phase_rad"],
                     "drive_s": drive})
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
        for k, (r, e_mean, e_peak, _) in enumerate(out):
            ax.loglog(r["wall_s"], max(e_mean, 1e-6), "o", ms=6)
            # solid-modal's points sit together (their distance from eb is the continuum's, not K's):
            # stagger the labels so that each stays legible
            ax.annotate(r["model"], (r["wall_s"], max(e_mean, 1e-6)), fontsize=7, xytext=(4, 2 - 9 * (k % 4)),
                        textcoords="offset points")
            ax.loglog(r["wall_s"], max(e_peak, 1e-6), "x", color="k", ms=5)
        for a in [r for r in rows if r["part"] == "auto" and r["band"] == band]:
            picked = [x for x in out if x[0]["model"] == "eb-modal K=%d" % a["modes"]]
            if picked:
                r0, e0 = picked[0][0], max(picked[0][1], 1e-6)
                ax.loglog(r0["wall_s"], e0, "o", ms=14, mfc="none", mec="r")
            ax.annotate("structure/modes = auto: K = %d (predicted %.1g)" % (a["modes"], a["predicted_truncation_error"]),
                        (0.02, 0.02), xycoords="axes fraction", fontsize=7, color="r")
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
    for a in [r for r in rows if r["part"] == "auto" and r["band"] == "dt"]:
        # cost ~ 1/dt: where auto's step lands on this axis
        coarse = max(dts)
        w_auto = wall[coarse] * coarse / a["dt_s"]
        ax.axvline(w_auto, color="r", ls="--", lw=0.8)
        ax.annotate("time/dt = auto: %.3g us (predicted %.0f %%)" % (a["dt_s"] * 1e6, 100 * a["predicted_dt_error"]),
                    (w_auto, 0.05), xycoords=("data", "axes fraction"), rotation=90, fontsize=7, color="r",
                    xytext=(2, 0), textcoords="offset points")
    n = len([r for r in rows if r["part"] == "dt" and r["dt_s"] == fine])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the 5-point sweep [s]")
    ax.set_ylabel("|band mean - finest dt's| / finest dt's (bars: combined s.e.)")
    ax.set_title("64 spheres, 400mV, lumped, 36-40 Hz: %d fills per dt; reference dt %.3g us" % (n, fine * 1e6),
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Coupled beam: tip response against the structure model and against dt")
    common.save_figure(fig, out_dir, "beam.png", plt)
    plot_run_length_and_solid(rows, out_dir, plt)


def run_length_summary(rows):
    """Per rule (in plan order): ensemble mean and s.e. of the band mean, mean wall and drive time,
    and the reference (the longest fixed run's ensemble)."""
    mine = [r for r in rows if r["part"] == "run length"]
    rules = list(dict.fromkeys(r["rule"] for r in mine))
    out = {}
    for rule in rules:
        these = [r for r in mine if r["rule"] == rule]
        out[rule] = {"stats": common.mean_stderr([r["band_mean_m"] for r in these]),
                     "wall_s": float(np.mean([r["wall_s"] for r in these])),
                     "drive_s": float(np.mean([r["drive_s"] for r in these])),
                     "converged": sum(r.get("converged", 0) for r in these), "n": len(these)}
    fixed = [k for k in rules if k.startswith("steady, fixed")]
    return out, fixed[-1]


def solid_summary(rows):
    mine = [r for r in rows if r["part"] == "solid"]
    ref = [r for r in mine if r["reference"]][0]
    return ref, [(r, abs(r["tip_amplitude_m"] / ref["tip_amplitude_m"] - 1.0),
                  abs(r["tip_phase_rad"] - ref["tip_phase_rad"])) for r in mine if not r["reference"]]


def plot_run_length_and_solid(rows, out_dir, plt):
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    ax = axes[0]
    out, ref_rule = run_length_summary(rows)
    ref, ref_se = out[ref_rule]["stats"]
    labels = {"rest, fixed": "from rest, fixed drive time", "steady, fixed": "from the steady state, fixed drive time",
              "rest, steady/": "from rest, steady-state rule (time/min 2 s)"}
    for kind, marker in (("rest, fixed", "o-"), ("steady, fixed", "^-"), ("rest, steady/", "s-")):
        xs, ys, es, names = [], [], [], []
        for rule, o in out.items():
            if not rule.startswith(kind) or rule == ref_rule:
                continue
            m, se = o["stats"]
            xs.append(o["wall_s"])
            ys.append(max(abs(m / ref - 1.0), 1e-5))
            es.append(np.hypot(se, ref_se) / ref)
            names.append("%s (%.1f s of drive)" % (rule, o["drive_s"]))
        if xs:
            ax.errorbar(xs, ys, yerr=es, fmt=marker, capsize=3, label=labels[kind])
            for x, y, n in zip(xs, ys, names):
                ax.annotate(n, (x, y), fontsize=7, xytext=(4, 2), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the 5-point sweep [s]")
    ax.set_ylabel("|band mean - reference| / reference (bars: combined s.e.)")
    ax.set_title("1 sphere, 200mV, lumped, 36-40 Hz, %d fills: reference %s" % (out[ref_rule]["n"], ref_rule),
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    ref_solid, others = solid_summary(rows)
    for r, e_amp, e_phase in others:
        ax.loglog(r["wall_s"], max(e_amp, 1e-6), "o")
        ax.annotate("%s (phase %.1e rad)" % (r["model"], e_phase), (r["wall_s"], max(e_amp, 1e-6)), fontsize=7,
                    xytext=(4, 2), textcoords="offset points")
    ax.axvline(ref_solid["wall_s"], color="k", ls="--", lw=0.8)
    ax.annotate("full solid: %.0f s" % ref_solid["wall_s"], (ref_solid["wall_s"], 0.3), fontsize=7, rotation=90,
                xycoords=("data", "axes fraction"), xytext=(-10, 0), textcoords="offset points")
    ax.set_xlabel("wall time of the point [s]")
    ax.set_ylabel("|tip amplitude / full solid's - 1|")
    ax.set_title("undamped 200mV, 38 Hz, solid refinement 0, %.2f s of drive:\nsolid-modal against %s"
                 % (ref_solid["drive_s"], ref_solid["model"]), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    common.save_figure(fig, out_dir, "beam_run_length_solid.png", plt)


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
    out, ref_rule = run_length_summary(rows)
    ref = out[ref_rule]["stats"][0]
    t = []
    for rule, o in out.items():
        m, se = o["stats"]
        t.append([rule, "%.2f" % o["drive_s"], "%d / %d" % (o["converged"], 5 * o["n"]) if "tolerance" in rule
                  else "-", "%.5g +- %.2g" % (m * 1e3, se * 1e3), "%+.2f %%" % (100 * (m / ref - 1.0)),
                  "%.1f" % o["wall_s"]])
    text += "\n1 sphere, 200mV, lumped, 36:40:1 Hz, fills particles/seed = 1..%d, against %s:\n\n" % (
        out[ref_rule]["n"], ref_rule)
    text += common.markdown_table(["rule", "mean drive per point [s]", "points converged", "band mean [mm]",
                                   "vs reference", "wall per sweep [s]"], t)
    t = []
    for a in [r for r in rows if r["part"] == "auto"]:
        if a["band"] == "dt":
            t.append(["64 spheres, 400mV, 36:40:1 Hz", "time/dt = auto: %.3g us" % (a["dt_s"] * 1e6),
                      "%.2g per impact" % a["predicted_dt_error"]])
        else:
            t.append(["undamped 200mV, %s (%s Hz)" % (a["band"], BANDS[a["band"]]), "structure/modes = auto: K = %d"
                      % a["modes"], "%.2g of the band's peak receptance" % a["predicted_truncation_error"]])
    if t:
        text += "\nWhat the automatic choices pick for these scenes:\n\n"
        text += common.markdown_table(["scene", "choice", "predicted error"], t)
    ref_solid, others = solid_summary(rows)
    t = [[ref_solid["model"] + " (reference)", "%.6g" % (ref_solid["tip_amplitude_m"] * 1e3),
          "%.5f" % ref_solid["tip_phase_rad"], "-", "%.1f" % ref_solid["wall_s"]]]
    for r, e_amp, e_phase in others:
        t.append([r["model"], "%.6g" % (r["tip_amplitude_m"] * 1e3), "%.5f" % r["tip_phase_rad"], "%.2g" % e_amp,
                  "%.1f" % r["wall_s"]])
    text += "\nUndamped 200mV at 38 Hz, solid refinement 0, %.2f s of drive from the linear steady state:\n\n" % (
        ref_solid["drive_s"])
    text += common.markdown_table(["model", "tip amplitude [mm]", "phase [rad]", "amplitude error", "wall [s]"], t)
    return text
