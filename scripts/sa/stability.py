"""Part (e): where the methods fail, measured, not assumed.

(e1) DEM laws (olson with both load increments, hertz-mindlin), one sphere against a wall, the
paper's three sizes, approach speeds 0.05-1 m/s: `pdamp impact --dt-list` at steps from t_c/128
to 8 t_c, 4 per octave (t_c the elastic Hertz contact time at that speed) against the same impact at
t_c/1024. Per impact: the largest step whose energy-loss error (1 - e^2) is at most 1 % (and 3
%) at that step and every finer one, and the largest stable step: the last before the first
that fails, where failing is creating energy (e > 1), a guard stopping the impact (overlap
beyond 10 % of R*, the sphere through the wall: `failure` in the JSON) or never separating.
Drawn with the step a run refuses (t_c/3) and the step `time/dt = auto` takes (3 %).
(e2) Failure modes: restitution against dt/t_c for the 0.79 mm sphere at 1 m/s; the midpoint
increment against the exact one when dt approaches tau1 (olson, 6.35 mm, whose contact spans
several tau1 = 2 us); Coulomb sign chatter: olson's always-sliding friction (eq. 13) at
oblique impacts whose slip stops during the contact, where the converged tangential
restitution is 0 and what is left at a finite step is the chatter (hertz-mindlin's tangential
spring converges to its own value instead).
(e3) The structure models' explicit step limit by bisection (`pdamp modes --measure-stability`,
fem/stability_probe.h) against the computed 2/omega_max.
(e3b) The structure models' step against accuracy: the undamped 200mV case at 38 Hz (on the
resonance's flank, where a period error shows most), structure only, 10 s of drive from the
linear steady state, stepped at Dt = time/substeps x 1 us (time/dt = 1 us): the tip amplitude
against the model's own at its automatic step (omega Dt = 0.005 at the drive); the step where
the error passes 1 % against the stable step.
(e4) Multi-rate coupling (`time/substeps`): the coupling mismatch (the energy the multi-rate
quadrature loses or creates) over the dissipated energy, against the sub-steps per structure
step, for a 1-sphere and the 64-sphere damper (lumped, 400mV, 38 Hz); the eb beam's (20
elements, stable step 1.44 us) sub-steps are refused above its stable step (exit 2).
"""
import os
import subprocess

import numpy as np

from . import common

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")
LAWS = [("olson", "midpoint"), ("olson", "exact"), ("hertz-mindlin", "midpoint")]
DIAMETERS = [0.79e-3, 1.59e-3, 6.35e-3]
SPEEDS = [0.05, 0.1, 0.2, 0.5, 1.0]
PER_CONTACT_POWERS = [k / 4.0 for k in range(-12, 29)]  # dt = t_c / 2^p: 8 t_c ... t_c/128
REFERENCE_STEPS = 1024.0


def label(law, increment):
    return law if law == "hertz-mindlin" else "olson (%s)" % increment


def impact_list(pdamp, settings, dts):
    """`pdamp impact --dt-list`: exit 1 when a step failed, with every step's results printed."""
    # time/accuracy 3 %: the per-impact step the chart draws as auto's (see impacts.py).
    settings = dict(settings, **{"time/accuracy": 0.03})
    cmd = [pdamp, "impact", "--dt-list", ", ".join(repr(x) for x in dts)] + common.sets(settings) + ["--json", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode not in (0, 1) or not done.stdout.strip():
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    return common.json_line(done.stdout)


def failure_kind(restitution, failure):
    if failure:
        if "left the cavity" in failure:
            return "through the wall"
        if "overlap passed" in failure:
            return "overlap guard"
        return "no separation"
    if restitution is None:
        return "no result"
    if restitution > 1.0:
        return "energy created (e > 1)"
    return ""


def limits(dts, errors, kinds):
    """Largest step with error <= 1 % / 3 % at it and every finer step; largest step before the
    first failure; the first failure's kind."""
    out = {"dt_1pct_s": None, "dt_3pct_s": None, "dt_stable_s": None, "first_failure": None, "dt_failed_s": None}
    ok1 = ok3 = True
    for dt, e, k in sorted(zip(dts, errors, kinds)):
        if k:
            out["first_failure"], out["dt_failed_s"] = k, dt
            break
        out["dt_stable_s"] = dt
        ok1 = ok1 and e <= 0.01
        ok3 = ok3 and e <= 0.03
        if ok1:
            out["dt_1pct_s"] = dt
        if ok3:
            out["dt_3pct_s"] = dt
    return out


def impact_rows(pdamp, quick):
    rows = []
    sizes = [0.79e-3, 6.35e-3] if quick else DIAMETERS
    speeds = [0.1, 1.0] if quick else SPEEDS
    for law, increment in LAWS:
        for d in sizes:
            for v in speeds:
                s = {"material/contact_law": law, "material/olson_increment": increment, "impact/target": "wall",
                     "impact/speed": v, "particles/diameter": d}
                probe = impact_list(pdamp, s, [1e-9])
                t_c = probe["hertz_collision_time_s"]
                ref = impact_list(pdamp, s, [t_c / REFERENCE_STEPS])
                dts = [t_c / 2.0 ** p for p in PER_CONTACT_POWERS]
                out = impact_list(pdamp, s, dts)
                loss_ref = 1.0 - ref["restitution"][0] ** 2
                errors, kinds = [], []
                for e, f in zip(out["restitution"], out["failure"]):
                    kinds.append(failure_kind(e, f))
                    errors.append(abs((1.0 - e * e) / loss_ref - 1.0) if e is not None else float("nan"))
                row = {"law": law, "increment": increment, "diameter_m": d, "speed_m_s": v, "collision_time_s": t_c,
                       "reference_restitution": ref["restitution"][0], "dt_s": out["dt_s"],
                       "restitution": out["restitution"], "loss_error": errors, "failure": kinds,
                       "refused_above_dt_s": out["refused_above_dt_s"], "auto_dt_s": out["auto_dt_s"]}
                row.update(limits(out["dt_s"], errors, kinds))
                rows.append(row)
    return rows


def tau1_rows(pdamp, quick):
    """olson on the 6.35 mm sphere at 0.1 m/s, both increments, steps 0.05-20 us (tau1 = 2 us)."""
    rows = []
    dts = [float(x) for x in np.logspace(np.log10(5e-8), np.log10(2e-5), 9 if quick else 17)]
    for increment in ("midpoint", "exact"):
        s = {"material/contact_law": "olson", "material/olson_increment": increment, "impact/speed": 0.1,
             "particles/diameter": 6.35e-3}
        ref = impact_list(pdamp, s, [1e-8])
        out = impact_list(pdamp, s, dts)
        loss_ref = 1.0 - ref["restitution"][0] ** 2
        rows.append({"increment": increment, "dt_s": out["dt_s"], "restitution": out["restitution"],
                     "reference_restitution": ref["restitution"][0], "collision_time_s": out["hertz_collision_time_s"],
                     "loss_error": [abs((1.0 - e * e) / loss_ref - 1.0) if e is not None else None
                                    for e in out["restitution"]]})
    return rows


def chatter_rows(pdamp, quick):
    """Oblique wall impacts of the 0.79 mm sphere at 0.5 m/s whose slip stops in the contact."""
    rows = []
    dts = [float(x) for x in np.logspace(-9, np.log10(5e-7), 7 if quick else 13)]
    for law in ("olson", "hertz-mindlin"):
        for angle in ([20.0] if quick else [5.0, 20.0]):
            s = {"material/contact_law": law, "impact/speed": 0.5, "impact/angle_deg": angle,
                 "particles/diameter": 0.79e-3}
            ref = impact_list(pdamp, s, [2.5e-10])
            out = impact_list(pdamp, s, dts)
            rows.append({"law": law, "angle_deg": angle, "dt_s": out["dt_s"],
                         "tangential_restitution": out["tangential_restitution"],
                         "reference_tangential_restitution": ref["tangential_restitution"][0]})
    return rows


def structure_rows(pdamp, quick):
    plan = [("lumped", {"structure/model": "lumped"})]
    for n in ([10] if quick else [10, 20, 40]):
        plan.append(("eb %d elements" % n, {"structure/model": "eb", "beam/elements": n}))
    plan.append(("eb-modal K=8", {"structure/model": "eb-modal", "structure/modes": 8}))
    plan.append(("solid-modal K=8, refinement 0", {"structure/model": "solid-modal", "structure/modes": 8,
                                                    "solid/refinement": 0}))
    plan.append(("solid (full), refinement 0", {"structure/model": "solid", "solid/refinement": 0}))
    rows = []
    for name, settings in plan:
        r = common.pdamp_json(pdamp, ["modes", os.path.join(CASES, "undamped_200mV.prm"), "--measure-stability"] +
                              common.sets(settings))
        rows.append({"model": name, "computed_s": r["stable_step_s"], "measured_s": r["measured_stable_step_s"],
                     "unstable_s": r["measured_unstable_step_s"], "trials": r["stability_trials"]})
    return rows


STRUCTURE_STEPS = {  # model: (settings, structure steps in us)
    "lumped": ({"structure/model": "lumped"}, [20, 50, 100, 200, 500, 1000, 2000, 4000]),
    "eb-modal K=2": ({"structure/model": "eb-modal", "structure/modes": 2}, [20, 50, 100, 200, 500, 1000]),
    "eb 10 elements": ({"structure/model": "eb", "beam/elements": 10}, [1, 2, 4, 5]),
}


def structure_step_rows(pdamp, quick):
    rows = []
    drive = 3.0 if quick else 10.0
    for name, (settings, steps) in STRUCTURE_STEPS.items():
        base = dict(settings, **{"drive/frequency": 38, "time/min": drive, "time/max": drive})
        args = ["run", os.path.join(CASES, "undamped_200mV.prm")]
        ref = common.pdamp_json(pdamp, args + common.sets(base))
        stable = common.pdamp_json(pdamp, ["modes", os.path.join(CASES, "undamped_200mV.prm")] +
                                   common.sets(settings))["stable_step_s"]
        for n in (steps[::2] if quick else steps):
            r = common.pdamp_json(pdamp, args + common.sets(dict(base, **{"time/dt": 1e-6, "time/substeps": n})))
            rows.append({"model": name, "step_s": n * 1e-6, "stable_s": stable, "tip_amplitude_m": r["tip_amplitude_m"],
                         "reference_m": ref["tip_amplitude_m"], "reference_step_s": ref["simulated_time_s"] / ref["steps"],
                         "error": abs(r["tip_amplitude_m"] / ref["tip_amplitude_m"] - 1.0), "wall_s": r["wall_time_s"]})
    return rows


def substep_rows(pdamp, quick):
    rows = []
    counts = [1, 2, 4, 8] if quick else [1, 2, 4, 8, 16, 32]
    for case in ("one_sphere_400mV", "spheres64_400mV"):
        for n in counts:
            r = common.pdamp_json(pdamp, ["run", os.path.join(CASES, case + ".prm")] + common.sets({
                "structure/model": "lumped", "drive/frequency": 38, "time/min": 0.2, "time/max": 0.2,
                "time/settle_max": 0.3, "time/substeps": n}))
            rows.append({"case": case, "substeps": n, "mismatch_j": r["coupling_mismatch_j"],
                         "dissipated_j": r["dissipated_j"], "tip_amplitude_m": r["tip_amplitude_m"],
                         "wall_s": r["wall_time_s"]})
    # eb with 20 elements: stable step 1.44 us, so 0.5 us x 3 sub-steps is refused before any work.
    for n in (2, 3):
        cmd = [pdamp, "run", os.path.join(CASES, "spheres64_400mV.prm"), "--json", "--quiet"] + common.sets({
            "structure/model": "eb", "beam/elements": 20, "drive/frequency": 38, "time/min": 0.05,
            "time/max": 0.05, "time/settle_max": 0.1, "time/substeps": n})
        done = subprocess.run(cmd, capture_output=True, text=True)
        rows.append({"case": "spheres64_400mV, eb 20 elements", "substeps": n, "exit_code": done.returncode,
                     "message": done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""})
    return rows


def run(pdamp, quick):
    return {"impacts": impact_rows(pdamp, quick), "tau1": tau1_rows(pdamp, quick),
            "chatter": chatter_rows(pdamp, quick), "structures": structure_rows(pdamp, quick),
            "structure_steps": structure_step_rows(pdamp, quick),
            "substeps": substep_rows(pdamp, quick)}


COLOURS = {0.79e-3: "C0", 1.59e-3: "C1", 6.35e-3: "C2"}


def plot(rows, out_dir, plt):
    imp = rows["impacts"]
    # (e1) limits against speed, one panel per law.
    fig, axes = plt.subplots(1, 3, figsize=(17, 5.5), sharey=True)
    for ax, (law, increment) in zip(axes, LAWS):
        for d in sorted({r["diameter_m"] for r in imp}):
            mine = sorted([r for r in imp if r["law"] == law and r["increment"] == increment and r["diameter_m"] == d],
                          key=lambda r: r["speed_m_s"])
            if not mine:
                continue
            v = [r["speed_m_s"] for r in mine]
            c = COLOURS[d]

            def series(key):
                return [r[key] if r[key] is not None else np.nan for r in mine]
            ax.loglog(v, series("dt_stable_s"), "s--", color=c, label="%.2f mm: largest stable" % (d * 1e3))
            ax.loglog(v, series("dt_1pct_s"), "o-", color=c, label="%.2f mm: 1 %% error" % (d * 1e3))
            ax.loglog(v, series("dt_3pct_s"), "^-", color=c, alpha=0.5, label="%.2f mm: 3 %% error" % (d * 1e3))
            ax.loglog(v, series("refused_above_dt_s"), ":", color=c, lw=2, label="%.2f mm: refused above (t_c/3)" % (d * 1e3))
            ax.loglog(v, series("auto_dt_s"), "-.", color=c, label="%.2f mm: time/dt = auto (3 %%)" % (d * 1e3))
        ax.axhline(5e-7, color="k", lw=0.8)
        ax.annotate("the paper's 0.5 us", (0.05, 5e-7), fontsize=7, xytext=(2, 3), textcoords="offset points")
        ax.set_xlabel("approach speed [m/s]")
        ax.set_title("%s, wall impacts (reference t_c/%d)" % (label(law, increment), REFERENCE_STEPS), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("time step [s]")
    axes[-1].legend(fontsize=6, ncol=1, loc="lower left")
    fig.suptitle("Where the DEM step fails: the largest stable step, the step of 1 % and 3 % energy-loss error, "
                 "what runs refuse and what auto takes")
    common.save_figure(fig, out_dir, "stability_dem.png", plt)

    # (e2) failure modes.
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    ax = axes[0]
    markers = {"energy created (e > 1)": "^", "overlap guard": "X", "through the wall": "P", "no separation": "D"}
    for i, (law, increment) in enumerate(LAWS):
        mine = [r for r in imp if r["law"] == law and r["increment"] == increment and r["diameter_m"] == 0.79e-3
                and r["speed_m_s"] == 1.0]
        if not mine:
            continue
        r = mine[0]
        x = [dt / r["collision_time_s"] for dt in r["dt_s"]]
        e = [v if v is not None else np.nan for v in r["restitution"]]
        ax.semilogx(x, e, "o-", color="C%d" % i, ms=3, label=label(law, increment))
        for xi, ei, k in zip(x, e, r["failure"]):
            if k:
                y = ei if np.isfinite(ei) and ei < 2.0 else 2.0
                ax.semilogx([xi], [y], markers.get(k, "x"), color="C%d" % i, ms=8)
    for k, m in markers.items():
        ax.plot([], [], m, color="gray", label=k)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axvline(1.0 / 3.0, color="k", ls=":", lw=1.5)
    ax.annotate("refused above t_c/3", (1.0 / 3.0, 0.1), rotation=90, fontsize=7, xytext=(-9, 0),
                textcoords="offset points")
    ax.set_ylim(0.0, 2.05)
    ax.set_xlabel("dt / t_c (t_c: elastic Hertz contact time)")
    ax.set_ylabel("restitution (clipped at 2; failures marked)")
    ax.set_title("0.79 mm sphere on a wall at 1 m/s: how the step fails", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    for r in rows["tau1"]:
        x = [dt / 2e-6 for dt in r["dt_s"]]
        y = [v if v is not None else np.nan for v in r["loss_error"]]
        ax.loglog(x, np.maximum(y, 1e-6), "o-", ms=3, label="olson (%s), t_c = %.0f us" % (r["increment"],
                                                                                         r["collision_time_s"] * 1e6))
    ax.axvline(1.0, color="k", ls=":", lw=1)
    ax.set_xlabel("dt / tau1 (tau1 = 2 us)")
    ax.set_ylabel("|energy-loss error| against dt = 10 ns")
    ax.set_title("6.35 mm on a wall at 0.1 m/s: the load increment near tau1", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[2]
    for i, r in enumerate(rows["chatter"]):
        y = [abs(v - r["reference_tangential_restitution"]) if v is not None else np.nan
             for v in r["tangential_restitution"]]
        ax.loglog(r["dt_s"], np.maximum(y, 1e-9), "o-" if r["law"] == "olson" else "s--", ms=3,
                  label="%s, %g deg (converged e_t = %.3g)" % (r["law"], r["angle_deg"],
                                                               r["reference_tangential_restitution"]))
    ax.axvline(5e-7, color="k", lw=0.8)
    ax.set_xlabel("dt [s]")
    ax.set_ylabel("|tangential restitution - converged (dt = 0.25 ns)|")
    ax.set_title("0.79 mm, 0.5 m/s, oblique: Coulomb sign chatter once slip stops", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    common.save_figure(fig, out_dir, "stability_failure_modes.png", plt)

    # (e3) + (e3b) + (e4)
    fig, axes = plt.subplots(1, 3, figsize=(18, 4.8))
    ax = axes[0]
    st = rows["structures"]
    y = np.arange(len(st))
    ax.errorbar([r["measured_s"] / r["computed_s"] - 1.0 for r in st], y,
                xerr=[[0.0] * len(st), [(r["unstable_s"] - r["measured_s"]) / r["computed_s"] for r in st]],
                fmt="o", capsize=3)
    ax.set_yticks(y)
    ax.set_yticklabels(["%s (%.3g s)" % (r["model"], r["computed_s"]) for r in st], fontsize=7)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("measured stable step / computed 2/omega_max - 1 (bar: to the first unstable step)")
    ax.set_title("structure models: explicit step limit by bisection", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax = axes[1]
    for k, name in enumerate(STRUCTURE_STEPS):
        mine = [r for r in rows.get("structure_steps", []) if r["model"] == name]
        if not mine:
            continue
        ax.loglog([r["step_s"] for r in mine], [max(r["error"], 1e-9) for r in mine], "o-", color="C%d" % k,
                  label="%s (stable step %.3g s)" % (name, mine[0]["stable_s"]))
        ax.axvline(mine[0]["stable_s"], color="C%d" % k, ls=":", lw=1.2)
    ax.axhline(0.01, color="k", lw=0.6, ls="--")
    ax.set_xlabel("structure step Dt [s] (dotted: each model's stable step)")
    ax.set_ylabel("|tip amplitude / at omega Dt = 0.005 - 1|")
    ax.set_title("structure only, 200mV at 38 Hz, 10 s from the steady state", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[2]
    for case in ("one_sphere_400mV", "spheres64_400mV"):
        mine = [r for r in rows["substeps"] if r["case"] == case]
        ax.loglog([r["substeps"] for r in mine], [max(abs(r["mismatch_j"]) / r["dissipated_j"], 1e-12) for r in mine],
                  "o-", label=case)
    ax.set_xlabel("DEM steps per structure step (time/substeps)")
    ax.set_ylabel("|coupling mismatch| / dissipated")
    ax.set_title("multi-rate coupling, lumped, 38 Hz, 0.2 s at dt 0.5 us", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    common.save_figure(fig, out_dir, "stability_structures.png", plt)


def fmt(x, scale=1e6, digits=3):
    return "-" if x is None else "%.*g" % (digits, x * scale)


def table(rows):
    t = []
    for r in rows["impacts"]:
        t.append([label(r["law"], r["increment"]), "%.2f" % (r["diameter_m"] * 1e3), "%g" % r["speed_m_s"],
                  fmt(r["collision_time_s"]), fmt(r["dt_1pct_s"]), fmt(r["dt_3pct_s"]), fmt(r["auto_dt_s"]),
                  fmt(r["refused_above_dt_s"]), fmt(r["dt_stable_s"]),
                  "%s at %s" % (r["first_failure"], fmt(r["dt_failed_s"])) if r["first_failure"] else "none up to 8 t_c"])
    text = "\nDEM, wall impacts (all steps in us; error: of 1 - e^2 against t_c/%d):\n\n" % REFERENCE_STEPS
    text += common.markdown_table(["law", "d [mm]", "v [m/s]", "t_c", "dt at 1 %", "dt at 3 %", "auto (3 %)",
                                   "refused above", "largest stable", "first failure"], t)
    t = []
    for r in rows["tau1"]:
        for dt, e, err in zip(r["dt_s"], r["restitution"], r["loss_error"]):
            t.append([r["increment"], fmt(dt), "%.3g" % (dt / 2e-6), "-" if e is None else "%.5f" % e,
                      "-" if err is None else "%.2g" % err])
    text += "\nolson, 6.35 mm, 0.1 m/s on a wall, against dt = 10 ns (tau1 = 2 us):\n\n"
    text += common.markdown_table(["increment", "dt [us]", "dt / tau1", "restitution", "energy-loss error"], t)
    t = []
    for r in rows["chatter"]:
        for dt, et in zip(r["dt_s"], r["tangential_restitution"]):
            t.append([r["law"], "%g" % r["angle_deg"], fmt(dt), "-" if et is None else "%.3g" % et,
                      "%.3g" % r["reference_tangential_restitution"]])
    text += "\nOblique wall impacts, 0.79 mm at 0.5 m/s: tangential restitution against dt:\n\n"
    text += common.markdown_table(["law", "angle [deg]", "dt [us]", "tangential restitution", "at dt = 0.25 ns"], t)
    t = [[r["model"], "%.6g" % r["computed_s"], "%.6g" % r["measured_s"], "%.6g" % r["unstable_s"],
          "%.5f" % (r["measured_s"] / r["computed_s"]), str(r["trials"])] for r in rows["structures"]]
    text += "\nStructure models, `pdamp modes CASE --measure-stability` (undamped_200mV):\n\n"
    text += common.markdown_table(["model", "computed 2/omega_max [s]", "largest stable [s]", "first unstable [s]",
                                   "stable / computed", "trials"], t)
    t = [[r["model"], fmt(r["step_s"]), fmt(r["stable_s"]), "%.3g" % (r["step_s"] * 2 * 3.141592653589793 * 38),
          "%.6g" % (r["tip_amplitude_m"] * 1e3), "%.2g" % r["error"], "%.2f" % r["wall_s"]]
         for r in rows.get("structure_steps", [])]
    if t:
        text += ("\nStructure step against accuracy (undamped 200mV, 38 Hz, structure only, from the steady state; "
                 "reference: the model at its automatic step, omega Dt = 0.005):\n\n")
        text += common.markdown_table(["model", "Dt [us]", "stable step [us]", "omega Dt at 38 Hz", "tip amplitude [mm]",
                                       "error", "wall [s]"], t)
    t = []
    for r in rows["substeps"]:
        if "exit_code" in r:
            t.append([r["case"], str(r["substeps"]), "exit %d" % r["exit_code"], r["message"][:110], "-", "-"])
        else:
            t.append([r["case"], str(r["substeps"]), "0", "%.3g" % (r["mismatch_j"] / r["dissipated_j"]),
                      "%.6g" % (r["tip_amplitude_m"] * 1e3), "%.2f" % r["wall_s"]])
    text += "\nMulti-rate coupling (lumped unless named, 38 Hz, 0.2 s of drive at dt 0.5 us):\n\n"
    text += common.markdown_table(["case", "substeps", "exit", "mismatch / dissipated (or message)",
                                   "tip amplitude [mm]", "wall [s]"], t)
    return text
