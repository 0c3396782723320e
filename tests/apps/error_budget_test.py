#!/usr/bin/python3
"""The validation set's error budget (scripts/error_budget.py) on a sweep file whose lines are
known: each line read from where the file keeps it, and the combined figure their root sum of
squares."""
import math
import os
import sys
import tempfile

import h5py
import numpy as np

ROOT = sys.argv[1]
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import error_budget as b  # noqa: E402

failures = []
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "s.h5")
    # Four points of one curve: two rigid flank points, a simulated peak (s.e. 1 %) and a
    # simulated point at 5 % s.e.; the step's predicted error 0.3 %, the modes' 0.04 %.
    a = np.array([1.0e-4, 2.0e-4, 1.5e-4, 0.5e-4])
    se = np.array([0.0, 2.0e-6, 7.5e-6, 0.0])
    with h5py.File(path, "w") as f:
        f.attrs["parameters"] = "subsection particles\n  set rigid_below = 0.9\nend\n"
        f["sweep/tip_amplitude"], f["sweep/tip_amplitude_stderr"] = a, se
        f["sweep/fill_model"] = np.array([2, 1, 1, 2])
        f["sweep/step/dt"], f["sweep/step/predicted_answer_error"] = [4e-7], [0.003]
        f["sweep/step"].attrs["auto_limit"] = "answer"
        f["sweep/modes/predicted_truncation_error"] = [4e-4]
    data = {"tip_amplitude": a, "tip_amplitude_stderr": se, "fill_model": np.array([2, 1, 1, 2])}
    sel = np.ones(4, bool)
    row = dict(path=path, case="one_sphere", a=2.0e-4, a_se=2.0e-6, band=1.2e-4, band_se=1.2e-6,
               checks=[(True, 0.001, 0.002, 37.5)])
    got = b.curve_budget(row, data, sel)
    # The step line is the prediction (0.3 %): the check's +0.1 +- 0.2 % resolves no change; no
    # stopping bias is measured for this fill; the peak is simulated.
    expected = math.sqrt(0.01 ** 2 + 0.003 ** 2 + 0.0004 ** 2)
    checks = {"chaos": 0.01, "simulated": 2, "above": 1, "worst": 0.05, "predicted": 0.003, "truncation": 4e-4,
              "rigid": 2, "rigid_below": 0.9, "combined": expected}
    for key, value in checks.items():
        if not math.isclose(got[key], value, rel_tol=1e-12):
            failures.append(f"{key}: {got[key]} against {value}")
    if got["limit"] != "answer" or got["peak_rigid"]:
        failures.append(f"limit {got['limit']}, peak rigid {got['peak_rigid']}")
    # A chaotic check (+5 +- 80 %) resolves nothing either; a resolved change larger than the
    # prediction (-0.4 +- 0.1 %) takes its place; a rigid peak adds the riding fill's bound.
    row["checks"] = [(True, 0.05, 0.8, 37.5)]
    if not math.isclose(b.curve_budget(row, data, sel)["combined"], expected, rel_tol=1e-12):
        failures.append("a check within its own error changed the step line")
    row["checks"] = [(True, -0.004, 0.001, 37.5)]
    data["fill_model"] = np.array([2, 2, 1, 2])
    got = b.curve_budget(row, data, sel)
    expected = math.sqrt(0.01 ** 2 + 0.004 ** 2 + 0.0004 ** 2 + b.RIGID_BOUND ** 2)
    if not (got["peak_rigid"] and math.isclose(got["combined"], expected, rel_tol=1e-12)):
        failures.append(f"rigid peak, measured step: combined {got['combined']} against {expected}")
    b.write([dict(row, model="lumped", level="200mV", curve="c")], [got], os.path.join(tmp, "budget.md"))
    text = open(os.path.join(tmp, "budget.md")).read()
    if "rigid below 0.9 g" not in text or "| lumped | 200mV | c |" not in text:
        failures.append("budget.md: " + text)
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
