"""Chart (g): the coupled point's answer, its tip amplitude, against the DEM step.

Each scene is one point of the lumped beam with its fill simulated (particles/model = dem), run
from its start for a fixed drive time at a list of steps, an ensemble of fills (particles/seed
1, 2, ...) at every step. The steps run from the largest a run accepts (the fastest contact the
scene can produce resolved in about 3 steps, coupling/step_choice.h) down to 4x finer than the
step the per-impact rule took (3 % of the energy lost by the fastest impact). A bouncing bed
decorrelates within cycles, so the same seed at two steps is not a paired sample: every run is an
independent draw of the chaotic answer, and a step's change is its ensemble mean's difference
from the finest step's, with the two ensembles' combined standard error. The x axis is the
resolution measure `time/dt = auto` uses, the steps per contact of the scene's typical impact
(`typical_steps_per_contact`, coupling/answer_error.h); the dashed line per scene is its bound of
the model's sensitivity (common.sensitivity_bound) times the per-impact envelope there: the model
`time/dt = auto` picks its step from.
"""
import concurrent.futures
import math
import os

import numpy as np

from . import common

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")

# (label, case file, frequency [Hz], start, drive [s], seeds, steps [s]). The 1 sphere bounces
# at the 400mV peak only when thrown (from the steady start it rides there) and is the noisiest
# answer (fill-to-fill scatter ~7 % over 8 s of drive; 4 fills resolved nothing): 16 fills. The
# 64 fill's 1 s runs scatter by ~0.6 % from fill to fill: 6 fills. The 512 fill runs 0.5 s of
# drive (0.8 s with its settling): ~15 min of one core a run at 0.1125 us, its finest step,
# the per-impact rule's own (0.116 us); 4x finer would be ~1 h a run on this machine.
SCENES = [
    ("1 x 6.35 mm, 400mV, 37.5 Hz, thrown", "one_sphere_400mV", 37.5, "thrown", 8.0, list(range(1, 17)), [3.5e-6, 1e-6, 2.5e-7]),
    ("64 x 1.59 mm, 400mV, 37.5 Hz (bouncing)", "spheres64_400mV", 37.5, "steady", 1.0, [1, 2, 3, 4, 5, 6],
     [8e-7, 5e-7, 2.5e-7, 1.25e-7, 5.6e-8]),
    ("64 x 1.59 mm, 200mV, 37.5 Hz (riding)", "spheres64_200mV", 37.5, "steady", 1.0, [1, 2, 3],
     [8e-7, 5e-7, 2.5e-7, 1.25e-7]),
    ("512 x 0.79 mm, 400mV, 37.5 Hz (bouncing)", "spheres512_400mV", 37.5, "steady", 0.5, [1, 2, 3],
     [4.5e-7, 4e-7, 2.25e-7, 1.125e-7]),
]
QUICK_SCENES = [
    ("64 x 1.59 mm, 400mV, 37.5 Hz, 0.3 s (lifting off)", "spheres64_400mV", 37.5, "steady", 0.3, [1, 2],
     [8e-7, 5e-7, 2.5e-7]),
]
KEEP = ["tip_amplitude_m", "tip_amplitude_stderr_m", "regime", "wall_time_s", "steps_per_contact",
        "predicted_dt_error", "largest_impact_speed_m_s", "cavity_speed_m_s", "largest_wall_closing_speed_m_s",
        "largest_pair_closing_speed_m_s", "typical_impact_speed_m_s", "typical_steps_per_contact",
        "predicted_typical_impact_error", "under_resolved_contacts"]


def one_run(pdamp, job):
    label, case, freq, start, drive, seed, dt = job
    r = common.pdamp_json(pdamp, ["run", os.path.join(CASES, case + ".prm")] + common.sets({
        "drive/frequency": repr(freq), "time/start": start, "structure/model": "lumped", "particles/model": "dem",
        "time/dt": repr(dt), "particles/seed": str(seed), "time/min": repr(drive), "time/max": repr(drive)}))
    row = {"part": "answer_step", "scene": label, "case": case, "frequency_hz": freq, "start": start,
           "drive_s": drive, "seed": seed, "dt_s": dt}
    row.update({k: r.get(k) for k in KEEP})
    return row


def run(pdamp, quick):
    jobs = [(label, case, f, start, drive, seed, dt)
            for label, case, f, start, drive, seeds, dts in (QUICK_SCENES if quick else SCENES)
            for dt in dts for seed in seeds]
    # Two at a time: the development machine's two cores.
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(lambda j: one_run(pdamp, j), jobs))


def scenes(rows):
    """Per scene, per step: the ensemble mean, its difference from the finest step's (relative)
    with the combined standard error, and the scene's sensitivity bound."""
    out = []
    for label in dict.fromkeys(r["scene"] for r in rows):
        mine = [r for r in rows if r["scene"] == label]
        steps = []
        for dt in sorted({r["dt_s"] for r in mine}, reverse=True):
            at = [r for r in mine if r["dt_s"] == dt]
            m, se = common.mean_stderr([r["tip_amplitude_m"] for r in at])
            steps.append({"dt_s": dt, "fills": len(at), "mean_m": m, "stderr_m": se,
                          "steps_per_contact": at[0]["steps_per_contact"],
                          "typical_steps_per_contact": at[0]["typical_steps_per_contact"],
                          "envelope": at[0]["predicted_typical_impact_error"],
                          "bouncing": sum(r["regime"] == "bouncing" for r in at),
                          "under_resolved": sum(r["under_resolved_contacts"] or 0 for r in at),
                          "wall_s": float(np.mean([r["wall_time_s"] for r in at]))})
        # A step run on one fill takes the fill-to-fill scatter pooled over the scene's other steps.
        dof = sum(p["fills"] - 1 for p in steps if p["fills"] > 1)
        if dof:
            pooled = sum((p["fills"] - 1) * p["fills"] * p["stderr_m"] ** 2 for p in steps if p["fills"] > 1) / dof
            for p in steps:
                if p["fills"] == 1:
                    p["stderr_m"] = math.sqrt(pooled)
        ref = steps[-1]
        for p in steps:
            p["relative"] = p["mean_m"] / ref["mean_m"] - 1.0
            p["relative_stderr"] = (math.hypot(p["stderr_m"], ref["stderr_m"]) if p is not ref else p["stderr_m"]) / \
                ref["mean_m"]
        bound = common.sensitivity_bound([(p["relative"], p["relative_stderr"], p["envelope"]) for p in steps[:-1]])
        out.append({"scene": label, "bound": bound, "steps": steps})
    return out


def plot(rows, out_dir, plt):
    fig, ax = plt.subplots(figsize=(8.5, 5.5))
    for k, sc in enumerate(scenes(rows)):
        st = sc["steps"][:-1]
        x = [p["typical_steps_per_contact"] for p in st]
        ax.errorbar(x, [max(abs(p["relative"]), 1e-6) for p in st], yerr=[p["relative_stderr"] for p in st],
                    fmt="o", ms=4, capsize=3, color="C%d" % k,
                    label="%s (bound %s)" % (sc["scene"], "%.3g" % sc["bound"] if sc["bound"] else "-"))
        if sc["bound"]:
            ax.plot(x, [sc["bound"] * p["envelope"] for p in st], "--", color="C%d" % k, lw=0.8)
    ax.plot([], [], "k--", lw=0.8, label="bound x per-impact envelope at the typical impact")
    # Where a scene's dashed line crosses the default time/accuracy, auto takes its step (unless
    # the fastest contact's 3.75 steps bind first).
    ax.axhline(0.01, color="k", lw=0.6, ls=":", label="time/accuracy default, 1 %")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("steps per contact of the typical impact (elastic Hertz time at 2 x cavity speed / dt)")
    ax.set_ylabel("|ensemble mean / finest step's - 1| (bars: combined s.e.)")
    ax.set_title("Coupled points, lumped beam, fill simulated: tip amplitude against the DEM step", fontsize=9)
    ax.legend(fontsize=6.5)
    ax.grid(True, which="both", alpha=0.3)
    common.save_figure(fig, out_dir, "answer_step.png", plt)


def table(rows):
    t, bounds = [], []
    for sc in scenes(rows):
        bounds.append([sc["scene"], "%.3g" % sc["bound"] if sc["bound"] is not None else "- (no step at 3 % or more)"])
        for p in sc["steps"]:
            t.append([sc["scene"], "%.3g" % (p["dt_s"] * 1e6), "%d" % p["fills"], "%.2f" % p["steps_per_contact"],
                      "%.1f" % p["typical_steps_per_contact"], "%.2g %%" % (100 * p["envelope"]),
                      "%.5g +- %.2g" % (p["mean_m"] * 1e3, p["stderr_m"] * 1e3),
                      "%+.2f +- %.2f" % (100 * p["relative"], 100 * p["relative_stderr"]),
                      "%d of %d" % (p["bouncing"], p["fills"]), "%d" % p["under_resolved"], "%.0f" % p["wall_s"]])
    text = common.markdown_table(
        ["scene", "dt [us]", "fills", "steps per fastest contact", "per typical contact",
         "per-impact envelope at typical", "tip amplitude [mm]", "vs finest [%]", "bouncing",
         "under-resolved contacts", "wall per run [s]"], t)
    text += ("\nBound of the sensitivity per scene: the largest (|vs finest| + 2 s.e.) / envelope over its steps "
             "whose envelope is at least %.0f %% (coupling/answer_error.h):\n\n" % (100 * common.SENSITIVITY_FLOOR))
    text += common.markdown_table(["scene", "bound"], bounds)
    return text
