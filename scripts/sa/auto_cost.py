"""Part (f): what `time/dt = auto` and `structure/modes = auto` choose for the validation cases, the
error they predict, and what auto costs against the fixed defaults.

Per damped case (apps/cases/olson2003/{one_sphere,spheres64,spheres512}_{200,400}mV.prm, lumped):
one point at 37.5 Hz at the fixed 0.5 us (0.45 us where 0.5 us is refused: the 512 fill at
400mV) and at `time/dt = auto`, the same short settling (time/settle_max 0.1 s) and drive
(0.1 s; --quick 0.03 s), giving the step, what set it, the predicted per-impact error of the
fastest impact, the predicted error of the tip amplitude, and the wall time per DEM step of the
drive. Every case (structure-only ones
too) on eb-modal with `structure/modes = auto` over its own frequency grid gives K and its
predicted truncation error. The validation set's wall time with auto is then each curve's
measured point time in the committed lumped set (docs/olson2003/set/lumped/*.h5, the sum of
`wall_time`; docs/speed-accuracy/README.md names the set it was run on) times the case's measured cost ratio per
simulated second, (us per step at auto / dt auto) / (us per step at 0.5 us / 0.5 us): the same
simulated time per point is assumed (the stopping rule's length does not follow dt). Curves
without particles keep the fixed step (auto has no contact to resolve).
Where the fill changes nothing: the 64 and 512 fills at 200mV at 34 and 36 Hz (cavity
acceleration ~0.02-0.05 g, far below the 1 g at which spheres leave the floor), simulated by DEM
against `particles/model = rigid` (the fill's mass carried rigidly), both from the linear steady
state over the same drive: the amplitude difference and the cost the rigid fill saves.
"""
import os

from . import common

CASES = os.path.join(common.ROOT, "apps", "cases", "olson2003")
SET = os.path.join(common.ROOT, "docs", "olson2003", "set", "lumped")
CURVES = ["undamped", "added_mass", "one_sphere", "spheres64", "spheres512"]
LEVELS = ["200mV", "400mV"]


def point_time(case):
    import h5py
    path = os.path.join(SET, case + ".h5")
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        return float(f["sweep/wall_time"][:].sum())


def run(pdamp, quick):
    rows = []
    drive = 0.03 if quick else 0.1
    # --quick: the 512 fill's points left out (at auto a tenth of a second of its drive is a minute)
    for curve in [c for c in CURVES if not (quick and c == "spheres512")]:
        for level in LEVELS:
            case = "%s_%s" % (curve, level)
            prm = os.path.join(CASES, case + ".prm")
            k = common.pdamp_json(pdamp, ["sweep", prm] + common.sets({
                "structure/model": "eb-modal", "structure/modes": "auto", "particles/count": 0,
                "time/min": 0.01, "time/max": 0.01}))
            row = {"case": case, "modes": k["modes"], "predicted_truncation_error": k["predicted_truncation_error"],
                   "fixed_point_time_s": point_time(case)}
            if curve in ("one_sphere", "spheres64", "spheres512"):
                fixed = "4.5e-07" if case == "spheres512_400mV" else "5e-07"  # 0.5 us is refused there
                for name, dt in (("fixed", fixed), ("auto", "auto")):
                    r = common.pdamp_json(pdamp, ["run", prm] + common.sets({
                        "structure/model": "lumped", "drive/frequency": 37.5, "time/dt": dt, "time/settle_max": 0.1,
                        "time/min": drive, "time/max": drive}))
                    row[name] = {"dt_s": r["dt_s"], "predicted_dt_error": r["predicted_dt_error"],
                                 "steps_per_contact": r["steps_per_contact"],
                                 "predicted_answer_error": r.get("predicted_answer_error"),
                                 "dt_auto_limit": r.get("dt_auto_limit"),
                                 "us_per_step": 1e6 * r["wall_time_s"] / r["steps"]}
                f, a = row["fixed"], row["auto"]
                row["cost_ratio"] = (a["us_per_step"] / a["dt_s"]) / (f["us_per_step"] / f["dt_s"])
            else:
                row["cost_ratio"] = 1.0
            rows.append(row)
    rows += ride_along_rows(pdamp, quick)
    return rows


def ride_along_rows(pdamp, quick):
    rows = []
    drive = 0.1 if quick else 0.5
    for case in ("spheres64_200mV",) if quick else ("spheres64_200mV", "spheres512_200mV"):
        for f in (34.0, 36.0):
            out = {"case": case, "part": "ride", "frequency_hz": f}
            for name in ("dem", "rigid"):
                r = common.pdamp_json(pdamp, ["run", os.path.join(CASES, case + ".prm")] + common.sets({
                    "structure/model": "lumped", "drive/frequency": f, "particles/model": name,
                    "time/min": drive, "time/max": drive}))
                out[name] = {"tip_amplitude_m": r["tip_amplitude_m"], "wall_s": r["wall_time_s"],
                             "settle_s": r["settle_time_s"]}
            rows.append(out)
    return rows


def curve_rows(rows):
    return [r for r in rows if r.get("part") != "ride"]


def totals(rows):
    rows = curve_rows(rows)
    fixed = sum(r["fixed_point_time_s"] for r in rows if r["fixed_point_time_s"] is not None)
    auto = sum(r["fixed_point_time_s"] * r["cost_ratio"] for r in rows if r["fixed_point_time_s"] is not None)
    return fixed, auto


def plot(rows, out_dir, plt):
    rows = curve_rows(rows)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    names = [r["case"] for r in rows if r["fixed_point_time_s"] is not None]
    fixed = [r["fixed_point_time_s"] for r in rows if r["fixed_point_time_s"] is not None]
    auto = [r["fixed_point_time_s"] * r["cost_ratio"] for r in rows if r["fixed_point_time_s"] is not None]
    x = range(len(names))
    ax.bar([i - 0.2 for i in x], fixed, 0.4, label="fixed 0.5 us (measured, docs/olson2003/set)")
    ax.bar([i + 0.2 for i in x], auto, 0.4, label="time/dt = auto (measured cost ratio x measured point time)")
    ax.set_yscale("log")
    ax.set_xticks(list(x))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize=7)
    ax.set_ylabel("point time of the curve [s], lumped")
    f, a = totals(rows)
    ax.set_title("validation set, lumped: %.0f s of point time fixed, %.0f s with auto (%.1fx)" % (f, a, a / f),
                 fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", axis="y", alpha=0.3)
    common.save_figure(fig, out_dir, "auto_cost.png", plt)


def table(rows):
    ride = [r for r in rows if r.get("part") == "ride"]
    rows = curve_rows(rows)
    t = []
    for r in rows:
        if "fixed" in r:
            f, a = r["fixed"], r["auto"]
            answer = lambda x: "%.2g" % x["predicted_answer_error"] if x.get("predicted_answer_error") else "-"
            dt = "%.3g (%.1f steps, %.2g, %s) / %.3g (%.1f steps, %.2g, %s; %s)" % (
                f["dt_s"] * 1e6, f["steps_per_contact"], f["predicted_dt_error"], answer(f), a["dt_s"] * 1e6,
                a["steps_per_contact"], a["predicted_dt_error"], answer(a), a.get("dt_auto_limit") or "-")
            cost = "%.2f / %.2f" % (f["us_per_step"], a["us_per_step"])
        else:
            dt, cost = "0.5 (no particles)", "-"
        t.append([r["case"], dt, cost, "%.2f" % r["cost_ratio"], "%d (%.2g)" % (r["modes"], r["predicted_truncation_error"]),
                  "-" if r["fixed_point_time_s"] is None else "%.0f" % r["fixed_point_time_s"],
                  "-" if r["fixed_point_time_s"] is None else "%.0f" % (r["fixed_point_time_s"] * r["cost_ratio"])])
    f, a = totals(rows)
    text = common.markdown_table(["case", "dt [us] fixed / auto (steps per fastest contact, its predicted "
                                  "per-impact error, the tip amplitude's; auto: set by)",
                                  "us per step fixed / auto", "cost ratio per simulated s",
                                  "eb-modal K = auto (truncation error)", "point time fixed [s]",
                                  "point time auto [s]"], t)
    text += ("\nThe lumped validation set: %.0f s of point time at its fixed steps, %.0f s with time/dt = auto "
             "(%.2fx; wall on 2 ranks is about half the point time).\n" % (f, a, a / f))
    t = []
    for r in ride:
        d, g = r["dem"], r["rigid"]
        t.append([r["case"], "%g" % r["frequency_hz"], "%.6g" % (d["tip_amplitude_m"] * 1e3),
                  "%.6g" % (g["tip_amplitude_m"] * 1e3), "%.2g" % (d["tip_amplitude_m"] / g["tip_amplitude_m"] - 1.0),
                  "%.2f / %.3f" % (d["wall_s"], g["wall_s"]), "%.1f" % (d["wall_s"] / max(g["wall_s"], 1e-9))])
    if t:
        text += "\nWhere the fill changes nothing: riding along below 1 g, DEM against particles/model = rigid:\n\n"
        text += common.markdown_table(["case", "f [Hz]", "tip amplitude DEM [mm]", "rigid fill [mm]", "DEM / rigid - 1",
                                       "wall of the point DEM / rigid [s]", "cost saved [x]"], t)
    return text
