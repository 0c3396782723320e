"""The error budget of each damped curve of a validation set (validate_olson2003.py writes it as
budget.md): what limits the accuracy of the curve's peak, line by line, each from what the sweep
file itself records or from the study that measured it.

- chaos: the peak point's standard error (the stopping rule's, fem/steady_state.h), the band
  mean's, and how many of the curve's simulated points stopped with more than the cases' 2 %
  (the damped cases' steady/tolerance); the largest of them.
- step: the tip amplitude's predicted error at the curve's step (`sweep/step/predicted_answer_error`,
  coupling/answer_error.h, calibrated in docs/speed-accuracy part g) and, where the sweep ran
  with --check-step, the measured change at half the step (`sweep/step_check/`, its peak point).
- stopping rule: the bias a point's stop leaves. Measured for the 64 fill at its 400mV peak (ten
  fills, the rule's stop against each fill's own 15-40 s amplitude, docs/point_convergence:
  mean -0.005 +- 0.04 %); for every curve the error bars cover the truth in 90-100 % of runs on
  the synthetic signals there, so the bias is inside the chaos line wherever the point converged.
  A point that stopped at time/max unconverged has only its error bar.
- modal truncation: the receptance error of the modes kept (`sweep/modes/predicted_truncation_error`,
  fem/modal_truncation.h); none on `lumped`, whose answer is its own model's.
- fill model: the points carried rigid (particles/model = auto) and the measured difference of a
  riding fill from the rigid one (docs/rigid-fill: <= 0.1 % +- 0.3 %, from the steady start up to
  0.95 g); it enters the peak only when the peak point is rigid.

The combined figure is the root sum of squares of the peak's lines (independent sources): chaos,
the step's prediction (or the measured change where the check resolves one larger than it:
beyond two of its standard errors; on a bouncing point the check's error is the fills' chaos,
often far above the step's effect, and says nothing of the step), the stopping bias where
measured, the truncation and, for a rigid peak, the fill model's bound.
"""
import math
import re

import h5py
import numpy as np

STEADY_TOLERANCE = 0.02  # the damped cases' steady/tolerance (apps/cases/olson2003)
STOP_BIAS = {"spheres64": (-0.00005, 0.0004)}  # docs/point_convergence: mean, its s.e. (relative)
RIGID_BOUND = 0.001 + 0.003  # docs/rigid-fill: riding fill against rigid, difference + its error


def file_lines(path):
    """What the sweep file at `path` records of its step and modes."""
    out = {"dt": float("nan"), "predicted": float("nan"), "limit": "-", "truncation": float("nan"),
           "rigid_below": float("nan")}
    with h5py.File(path, "r") as f:
        text = f.attrs.get("parameters", b"")
        found = re.search(r"set rigid_below\s*=\s*(\S+)", text.decode() if isinstance(text, bytes) else text)
        if found:
            out["rigid_below"] = float(found.group(1))
        if "sweep/step" in f:
            g = f["sweep/step"]
            out["dt"] = float(g["dt"][0])
            if "predicted_answer_error" in g:
                out["predicted"] = float(g["predicted_answer_error"][0])
            out["limit"] = str(g.attrs.get("auto_limit", "-"))
        if "sweep/modes/predicted_truncation_error" in f:
            out["truncation"] = float(f["sweep/modes/predicted_truncation_error"][0])
    return out


def curve_budget(row, data, sel):
    """One damped curve's lines (relative, fractions of its peak amplitude)."""
    a, se = data["tip_amplitude"][sel], data["tip_amplitude_stderr"][sel]
    fill = data["fill_model"][sel] if "fill_model" in data else np.ones(len(a), int)
    simulated = fill == 1  # sweep/fill_model_codes: 1 dem, 2 rigid
    rel = np.where(a > 0, se / np.where(a > 0, a, 1.0), np.inf)
    above = simulated & (rel > STEADY_TOLERANCE)
    lines = file_lines(row["path"])
    peak_index = int(np.argmax(a))
    peak_rigid = fill[peak_index] == 2
    checks = [c for c in row["checks"] if c[0]]
    step = lines["predicted"] if lines["predicted"] == lines["predicted"] else 0.0
    if checks and abs(checks[0][1]) > 2.0 * checks[0][2]:
        step = max(step, abs(checks[0][1]))  # a change the check resolves
    bias = STOP_BIAS.get(row["case"])
    stop = (abs(bias[0]) + bias[1]) if bias else 0.0
    truncation = lines["truncation"] if lines["truncation"] == lines["truncation"] else 0.0
    fill_line = RIGID_BOUND if peak_rigid else 0.0
    chaos = row["a_se"] / row["a"]
    return dict(chaos=chaos, band=row["band_se"] / row["band"] if row["band"] == row["band"] else float("nan"),
                simulated=int(simulated.sum()), above=int(above.sum()),
                worst=float(rel[simulated].max()) if simulated.any() else float("nan"),
                dt=lines["dt"], predicted=lines["predicted"], limit=lines["limit"], checks=checks,
                bias=bias, truncation=lines["truncation"], rigid=int((fill == 2).sum()), peak_rigid=peak_rigid,
                rigid_below=lines["rigid_below"],
                combined=math.sqrt(chaos ** 2 + step ** 2 + stop ** 2 + truncation ** 2 + fill_line ** 2))


def percent(x, digits=2):
    return "-" if x != x else f"{100 * x:.{digits}f} %"


def write(rows, budgets, path):
    """budget.md: one row per damped curve (rows and budgets in the same order)."""
    thresholds = sorted(set(f"{b['rigid_below']:g}" for b in budgets if b["rigid_below"] == b["rigid_below"]))
    with open(path, "w") as t:
        t.write("| model | level | curve | peak [mm] | chaos: peak s.e. / band-mean s.e. | simulated points above "
                f"{100 * STEADY_TOLERANCE:g} % s.e. (largest) | step: dt, predicted (limit) | step check at the peak: "
                "half - full +- s.e. | stopping rule | modal truncation | fill model: rigid points | combined (peak) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r, b in zip(rows, budgets):
            check = (f"{100 * b['checks'][0][1]:+.2f} +- {100 * b['checks'][0][2]:.2f} %" if b["checks"] else "-")
            stop = (f"{100 * b['bias'][0]:+.3f} +- {100 * b['bias'][1]:.3f} % (measured)" if b["bias"]
                    else "inside the s.e. (coverage)")
            fill = f"{b['rigid']} (peak {'rigid' if b['peak_rigid'] else 'simulated'})"
            t.write(f"| {r['model']} | {r['level']} | {r['curve']} | {1e3 * r['a']:.4f} | {percent(b['chaos'])} / "
                    f"{percent(b['band'])} | {b['above']} of {b['simulated']} ({percent(b['worst'], 1)}) | "
                    f"{1e6 * b['dt']:.3f} us, {percent(b['predicted'])} ({b['limit']}) | {check} | {stop} | "
                    f"{percent(b['truncation'], 3)} | {fill} | {percent(b['combined'])} |\n")
        t.write(f"\nFill model: `particles/model = auto`, rigid below {' / '.join(thresholds) or '?'} g of the acceleration a "
                "start can reach (docs/rigid-fill); a rigid peak carries the riding fill's bound "
                f"({100 * RIGID_BOUND:.1f} %). Lines and their sources: scripts/error_budget.py.\n")
