"""Chart (b): the shaken cavity's mean dissipated power against dt, with ensemble errors.

The peers' scene (apps/cases/peers/shake_fill{64,512}.prm: their box, start files and
hertz-mindlin law; olson too for the 64 fill in the full run) in two regimes: the 5 g gas and
the bed riding along at 0.8 g (40 Hz, sin, after 0.1 s of settling, as `pdamp bench --scene
ride`). A bouncing fill is chaotic, so each dt is an ensemble of N starts (sphere 1 moved by
k x 1e-13 m) and the chart shows the ensemble mean's difference from the finest step's, with
the combined standard error as its bar: a difference below the bar is chaos, not dt. Cost is
the mean wall time of one run. A step the scene cannot resolve (fewer than 3 steps per contact
at its fastest impact) is refused by pdamp (exit 2) and shown as such.
"""
import concurrent.futures
import math
import os
import subprocess
import tempfile

import numpy as np

from . import common

PEERS = os.path.join(common.ROOT, "apps", "cases", "peers")
SCENES = {  # name: settings of the shake (the bench's scenes, apps/commands/command_bench.cc)
    "gas": {"time/settle": 0.02, "shake/form": "one-minus-cos", "shake/amplitude": 7.765318840e-4},
    "ride": {"time/settle": 0.1, "shake/form": "sin", "shake/amplitude": 0.8 * 9.81 / (2 * math.pi * 40.0) ** 2},
}


def plan(quick):
    """(law, fill, scene, dts, starts, duration) of each curve."""
    if quick:
        return [("hertz-mindlin", 64, s, [5e-7, 2.5e-7, 1.25e-7], 6, 0.05) for s in SCENES]
    # The 512 bed riding along costs ~35 us a step: 8 starts at 4 steps would be ~40 minutes on
    # two cores, so the full set leaves it out (its gas is in).
    curves = []
    for s in SCENES:
        curves.append(("hertz-mindlin", 64, s, [1e-6, 5e-7, 2.5e-7, 1.25e-7, 6.25e-8], 16, 0.1))
        curves.append(("olson", 64, s, [1e-6, 5e-7, 2.5e-7, 1.25e-7, 6.25e-8], 8, 0.1))
    # Down to 4x finer than the per-impact rule's 0.16 us for this gas, so that the answer's own
    # chart reaches as far as the rule it replaced (coupling/answer_error.h).
    curves.append(("hertz-mindlin", 512, "gas", [1e-6, 5e-7, 2.5e-7, 1.25e-7, 6.25e-8, 4e-8], 8, 0.05))
    return curves


def shake(pdamp, law, fill, scene, dt, start, duration):
    args = ["shake", os.path.join(PEERS, "shake_fill%d.prm" % fill)] + common.sets(dict(SCENES[scene], **{
        "material/contact_law": law, "time/dt": dt if dt == "auto" else repr(dt), "particles/start_file": start,
        "shake/duration": duration, "shake/window": duration}))
    cmd = [pdamp] + args + ["--json", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode == 2:
        return {"refused": done.stderr.strip()}
    if done.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    return common.json_line(done.stdout)


def run(pdamp, quick):
    with tempfile.TemporaryDirectory() as tmp:
        jobs = []
        for law, fill, scene, dts, n, duration in plan(quick):
            starts = [common.moved_start_file(os.path.join(PEERS, "data.fill%d" % fill), k, tmp) for k in range(n)]
            for dt in dts:
                for k, start in enumerate(starts):
                    jobs.append((law, fill, scene, dt, k, start, duration))
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            results = list(pool.map(lambda j: shake(pdamp, j[0], j[1], j[2], j[3], j[5], j[6]), jobs))
    curves = {}
    for (law, fill, scene, dt, k, _, duration), r in zip(jobs, results):
        c = curves.setdefault((law, fill, scene), {"law": law, "fill": fill, "scene": scene, "duration_s": duration,
                                                  "dt_s": [], "power_w": [], "wall_s": [], "refused": {},
                                                  "typical_steps_per_contact": [], "predicted_typical_impact_error": []})
        if "refused" in r:
            c["refused"][repr(dt)] = r["refused"]
            continue
        if dt not in c["dt_s"]:
            c["dt_s"].append(dt)
            c["power_w"].append([])
            c["wall_s"].append([])
            # The resolution measure of the answer's error model (coupling/answer_error.h).
            c["typical_steps_per_contact"].append(r["typical_steps_per_contact"])
            c["predicted_typical_impact_error"].append(r["predicted_typical_impact_error"])
        i = c["dt_s"].index(dt)
        c["power_w"][i].append(r["power_w"])
        c["wall_s"][i].append(r["us_per_step"] * 1e-6 * r["steps"])
    # The step time/dt = auto takes for each curve's scene (time/accuracy's default), for the chart.
    for (law, fill, scene), c in curves.items():
        a = shake(pdamp, law, fill, scene, "auto", os.path.join(PEERS, "data.fill%d" % fill), 1e-3)
        c["auto_dt_s"] = a["dt_s"]
    return list(curves.values())


def summary(c):
    """Per dt: mean power, its standard error, the difference from the finest dt's mean
    (relative) and its combined standard error (relative), mean wall time."""
    stats = [common.mean_stderr(p) for p in c["power_w"]]
    fine = int(np.argmin(c["dt_s"]))
    ref, ref_se = stats[fine]
    out = []
    for i, dt in enumerate(c["dt_s"]):
        m, se = stats[i]
        out.append({"dt_s": dt, "mean_w": m, "stderr_w": se, "difference": (m - ref) / ref,
                    "combined_stderr": math.hypot(se, ref_se) / ref if i != fine else se / ref,
                    "wall_s": float(np.mean(c["wall_s"][i])), "finest": i == fine,
                    "typical_steps_per_contact": c.get("typical_steps_per_contact", [None] * len(c["dt_s"]))[i],
                    "predicted_typical_impact_error": c.get("predicted_typical_impact_error",
                                                            [None] * len(c["dt_s"]))[i]})
    return out


def plot(rows, out_dir, plt):
    fig, axes = plt.subplots(1, len(SCENES), figsize=(13, 5))
    for ax, scene in zip(axes, SCENES):
        for k, c in enumerate(r for r in rows if r["scene"] == scene):
            s = [x for x in summary(c) if x["dt_s"] != min(c["dt_s"])]
            if not s:
                continue
            wall = [x["wall_s"] for x in s]
            diff = [max(abs(x["difference"]), 1e-5) for x in s]
            bar = [x["combined_stderr"] for x in s]
            ax.errorbar(wall, diff, yerr=bar, fmt="o-", ms=4, capsize=3, color="C%d" % k,
                        label="%s, %d spheres (%d starts)" % (c["law"], c["fill"], len(c["power_w"][0])))
            for x, w, d in zip(s, wall, diff):
                ax.annotate("%.3g us" % (x["dt_s"] * 1e6), (w, d), fontsize=6, xytext=(3, 3),
                            textcoords="offset points")
            if "auto_dt_s" in c:
                # Where time/dt = auto lands, on this curve's cost axis (cost ~ 1/dt).
                near = min(s, key=lambda x: abs(math.log(x["dt_s"] / c["auto_dt_s"])))
                w_auto = near["wall_s"] * near["dt_s"] / c["auto_dt_s"]
                ax.axvline(w_auto, color="C%d" % k, ls="--", lw=0.8)
                ax.annotate("auto %.3g us" % (c["auto_dt_s"] * 1e6), (w_auto, 0.6), xycoords=("data", "axes fraction"),
                            rotation=90, fontsize=6, color="C%d" % k, xytext=(2, 0), textcoords="offset points")
            for dt in c["refused"]:
                ax.annotate("dt %s us refused (< 3 steps per contact)" % (float(dt) * 1e6), (0.02, 0.95 - 0.05 * k),
                            xycoords="axes fraction", fontsize=7, color="C%d" % k)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time of one run [s]")
        ax.set_title("%s: |mean power - finest dt's| / finest dt's (bars: combined s.e.)" % scene, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="lower left")
    axes[0].set_ylabel("relative difference of the mean dissipated power")
    fig.suptitle("Shaken cavity (the peers' scene): mean dissipated power against cost; reference: each curve's finest dt")
    common.save_figure(fig, out_dir, "shaken_dt.png", plt)


def sensitivity(c):
    """The curve's bound of the answer-error model's sensitivity (common.sensitivity_bound), from
    each step's difference from the finest with its combined standard error."""
    return common.sensitivity_bound([(x["difference"], x["combined_stderr"], x["predicted_typical_impact_error"])
                                     for x in summary(c) if not x["finest"] and x["predicted_typical_impact_error"]])


def table(rows):
    out = []
    for c in rows:
        for x in summary(c):
            n, e = x["typical_steps_per_contact"], x["predicted_typical_impact_error"]
            out.append([c["law"], c["fill"], c["scene"], "%.3g" % (x["dt_s"] * 1e6), len(c["power_w"][0]),
                        "%.1f" % n if n else "-", "%.2g %%" % (100 * e) if e else "-",
                        "%.4g +- %.2g" % (x["mean_w"], x["stderr_w"]),
                        "%+.2f %% +- %.2f %%" % (100 * x["difference"], 100 * x["combined_stderr"]),
                        "%.2f" % x["wall_s"]])
        for dt, why in c["refused"].items():
            out.append([c["law"], c["fill"], c["scene"], "%.3g" % (float(dt) * 1e6), "-", "-", "-", "refused",
                        why.split(": ", 2)[-1][:60], "-"])
        if "auto_dt_s" in c:
            out.append([c["law"], c["fill"], c["scene"], "auto: %.3g" % (c["auto_dt_s"] * 1e6), "-", "-", "-", "-", "-",
                        "-"])
    text = common.markdown_table(["law", "fill", "scene", "dt [us]", "starts", "steps per typical contact",
                                  "per-impact envelope there", "mean power [W]", "vs finest dt", "wall per run [s]"], out)
    bounds = [[c["law"], c["fill"], c["scene"], "%.3g" % sensitivity(c)] for c in rows if sensitivity(c) is not None]
    if bounds:
        text += ("\nBound of the sensitivity per curve: the largest (|vs finest| + 2 s.e.) / envelope over its steps "
                 "whose envelope is at least %.0f %% (coupling/answer_error.h):\n\n" % (100 * common.SENSITIVITY_FLOOR))
        text += common.markdown_table(["law", "fill", "scene", "bound"], bounds)
    return text
