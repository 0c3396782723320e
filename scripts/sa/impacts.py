"""Chart (a): single impacts against the step.

Each law (olson with both load increments, hertz-mindlin), both targets (wall, sphere), three
sphere sizes (the paper's 0.79 / 1.59 / 6.35 mm) at approach speeds 0.05-1 m/s, run by
`pdamp impact --dt-list` at steps from 10 ns to 1 us. The reference is the same impact at
REFERENCE_DT. Errors: of the energy lost per impact, 1 - e^2 (what a damper's dissipation scales
with; e itself hides it: 0.92978 against 0.92513 is 0.5 % in e, 6 % in 1 - e^2), of the contact
time and of the peak normal force, each relative to the reference. The same errors are then
plotted against the steps per contact, t_c / dt, where the sizes and speeds collapse: that
curve is what `time/dt = auto` reads (docs/speed-accuracy/README.md).
"""

import numpy as np

from . import common

REFERENCE_DT = 2.5e-9  # 4x below the finest charted step; the 0.79 mm contact at 1 m/s (2.1 us) gets ~850 steps
LAWS = [("olson", "midpoint"), ("olson", "exact"), ("hertz-mindlin", "midpoint")]
TARGETS = ["wall", "sphere"]
DIAMETERS = [0.79e-3, 1.59e-3, 6.35e-3]
SPEEDS = [0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0]
PER_CONTACT = [2, 2.5, 3, 4, 5, 6, 8, 10, 13, 16, 20, 25, 32]


def steps_grid(quick):
    n = 9 if quick else 17
    return sorted(set([float(x) for x in np.logspace(-8, -6, n)] + [5e-7]))  # 5e-7: the paper's step


def label(law, increment):
    return law if law == "hertz-mindlin" else "olson (%s)" % increment


def run(pdamp, quick):
    """All impacts; returns the rows (one per law, target, size, speed)."""
    dts = steps_grid(quick)
    speeds = [0.05, 0.3, 1.0] if quick else SPEEDS
    rows = []
    for law, increment in LAWS:
        for target in TARGETS:
            for d in DIAMETERS:
                for v in speeds:
                    # time/accuracy 3 %: the per-impact rule's knee the chart marks (an impact's
                    # own auto, `pdamp impact`, takes the case's time/accuracy, 1 % by default).
                    s = common.sets({"material/contact_law": law, "material/olson_increment": increment,
                                     "impact/target": target, "impact/speed": v, "particles/diameter": d,
                                     "time/accuracy": 0.03})
                    ref = common.pdamp_json(pdamp, ["impact", "--dt-list", repr(REFERENCE_DT)] + s)
                    # The charted steps, and steps of 2-32 per contact for every size: 1 us gives a
                    # 6.35 mm sphere ~30 steps, so the fixed grid alone never shows its coarse end.
                    t_c = ref["hertz_collision_time_s"]
                    mine = sorted(set(dts + [t_c / n for n in PER_CONTACT if t_c / n < 1e-5]))
                    out = common.pdamp_json(pdamp, ["impact", "--dt-list", ", ".join(repr(x) for x in mine)] + s)
                    rows.append({"law": law, "increment": increment, "target": target, "diameter_m": d,
                                 "speed_m_s": v, "reference_dt_s": REFERENCE_DT,
                                 "reference": {k: ref[k][0] for k in ("restitution", "contact_time_s", "max_force_n")},
                                 "collision_time_estimate_s": out["hertz_collision_time_s"],
                                 # steps per contact time/dt = auto takes (time/accuracy 3 %)
                                 "auto_steps_per_contact": out["hertz_collision_time_s"] / out["auto_dt_s"],
                                 "dt_s": out["dt_s"], "restitution": out["restitution"],
                                 "contact_time_s": out["contact_time_s"], "max_force_n": out["max_force_n"],
                                 "wall_time_s": out["wall_time_s"]})
    return rows


def errors(row):
    """Relative errors per step: energy lost per impact (1 - e^2), contact time, peak force."""
    e_ref = row["reference"]["restitution"]
    loss_ref = 1.0 - e_ref ** 2
    e = np.array(row["restitution"])
    return {
        "energy_loss": np.abs((1.0 - e ** 2) - loss_ref) / loss_ref,
        "contact_time": np.abs(np.array(row["contact_time_s"]) / row["reference"]["contact_time_s"] - 1.0),
        "peak_force": np.abs(np.array(row["max_force_n"]) / row["reference"]["max_force_n"] - 1.0),
    }


def steps_per_contact(row):
    """t_c / dt with t_c the law's elastic Hertz estimate at the approach speed: what a run can
    compute before it starts (dem/step_accuracy.h), within ~3-7 % of the measured contact time."""
    return row["collision_time_estimate_s"] / np.array(row["dt_s"])


def envelope(rows, quantity, bins):
    """Worst error over every row at each steps-per-contact bin edge and above (a monotone
    envelope: the error a step can carry at n or more steps per contact)."""
    n_all, e_all = [], []
    for r in rows:
        n_all += list(steps_per_contact(r))
        e_all += list(errors(r)[quantity])
    n_all, e_all = np.array(n_all), np.array(e_all)
    return [float(e_all[n_all >= b].max()) if np.any(n_all >= b) else float("nan") for b in bins]


def plot(rows, out_dir, plt):
    """Two charts: errors against dt for each law (0.79 mm, every speed); the energy-loss error
    against steps per contact for everything, with the envelope."""
    quantities = [("energy_loss", "energy lost per impact, 1 - e$^2$"), ("contact_time", "contact time"),
                  ("peak_force", "peak normal force")]
    fig, axes = plt.subplots(3, 3, figsize=(14, 11), sharex=True, sharey="row")
    for col, (law, increment) in enumerate(LAWS):
        for r in rows:
            if (r["law"], r["increment"]) != (law, increment) or abs(r["diameter_m"] - 0.79e-3) > 1e-9:
                continue
            err = errors(r)
            for row_i, (q, title) in enumerate(quantities):
                ax = axes[row_i][col]
                ax.loglog(r["dt_s"], np.maximum(err[q], 1e-9), "o-" if r["target"] == "wall" else "s--", ms=3,
                          label="%s, %.2g m/s" % (r["target"], r["speed_m_s"]))
                ax.set_title("%s: %s" % (label(law, increment), title), fontsize=9)
        for row_i in range(3):
            axes[row_i][col].axhline(0.01, color="k", lw=0.6, ls=":")
            axes[row_i][col].grid(True, which="both", alpha=0.3)
        axes[2][col].set_xlabel("dt [s]")
    for row_i in range(3):
        axes[row_i][0].set_ylabel("relative error")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Single impacts, 0.79 mm steel sphere: error against the step "
                 "(reference: the same impact at dt = %g s; dotted: 1 %%)" % REFERENCE_DT)
    common.save_figure(fig, out_dir, "impacts_dt.png", plt)

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8), sharey=True)
    bins = np.logspace(0.3, 3, 40)
    for col, (law, increment) in enumerate(LAWS):
        ax = axes[col]
        mine = [r for r in rows if (r["law"], r["increment"]) == (law, increment)]
        for r in mine:
            ax.loglog(steps_per_contact(r), np.maximum(errors(r)["energy_loss"], 1e-9), ".", ms=3,
                      color="C%d" % DIAMETERS.index(r["diameter_m"]))
        ax.loglog(bins, np.maximum(envelope(mine, "energy_loss", bins), 1e-9), "k-", lw=1.2, label="worst at >= n")
        for k, d in enumerate(DIAMETERS):
            ax.plot([], [], ".", color="C%d" % k, label="%.2f mm" % (d * 1e3))
        ax.axhline(0.01, color="k", lw=0.6, ls=":")
        autos = [r["auto_steps_per_contact"] for r in mine if "auto_steps_per_contact" in r]
        if autos:
            # Where time/dt = auto lands: the envelope's 3 % knee, with the 1.25 margin.
            ax.axvline(autos[0], color="r", lw=1.0, ls="--")
            ax.axhline(0.03, color="r", lw=0.6, ls=":")
            ax.annotate("time/dt = auto (3 %%): %.1f steps" % autos[0], (autos[0], 1e-7), fontsize=7, rotation=90,
                        xytext=(3, 0), textcoords="offset points", color="r", va="bottom")
        ax.set_title(label(law, increment), fontsize=10)
        ax.set_xlabel("steps per contact, t_c / dt (t_c: elastic Hertz estimate)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("relative error of 1 - e$^2$")
    axes[0].legend(fontsize=8)
    fig.suptitle("Energy lost per impact: error against steps per contact (walls and pairs, 0.05-1 m/s)")
    common.save_figure(fig, out_dir, "impacts_steps_per_contact.png", plt)


ENVELOPE_STEPS = [3, 4, 5, 6, 8, 10, 13, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128]


def table(rows):
    """Markdown: per law, the steps per contact above which the worst energy-loss error stays
    below 10 %, 3 %, 1 %, 0.3 %, and the paper's 0.5 us on the 0.79 mm sphere."""
    bins = np.logspace(0.3, 3, 200)
    out = []
    for law, increment in LAWS:
        mine = [r for r in rows if (r["law"], r["increment"]) == (law, increment)]
        env = np.array(envelope(mine, "energy_loss", bins))
        need = []
        for acc in (0.1, 0.03, 0.01, 0.003):
            ok = np.where(env <= acc)[0]
            need.append("%.1f" % bins[ok[0]] if len(ok) else "> %.0f" % bins[-1])
        paper = []
        for r in mine:
            if abs(r["diameter_m"] - 0.79e-3) < 1e-9:
                k = int(np.argmin(np.abs(np.array(r["dt_s"]) - 5e-7)))
                if abs(r["dt_s"][k] - 5e-7) < 1e-9:
                    paper.append(errors(r)["energy_loss"][k])
        out.append([label(law, increment)] + need + ["%.1f %%" % (100 * max(paper)) if paper else "-"])
    text = common.markdown_table(["law", "n for 10 %", "n for 3 %", "n for 1 %", "n for 0.3 %",
                                  "worst at 0.5 us, 0.79 mm"], out)
    # The envelope itself, as dem/step_accuracy.cc holds it.
    env_rows = []
    for law, increment in LAWS:
        mine = [r for r in rows if (r["law"], r["increment"]) == (law, increment)]
        env_rows.append([label(law, increment)] + ["%.3g" % x for x in envelope(mine, "energy_loss", ENVELOPE_STEPS)])
    text += "\nWorst relative error of 1 - e^2 at n or more steps per contact:\n\n"
    text += common.markdown_table(["law"] + ["n=%d" % n for n in ENVELOPE_STEPS], env_rows)
    return text
