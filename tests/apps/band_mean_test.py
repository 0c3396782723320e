#!/usr/bin/python3
"""The validation table's band mean (scripts/validate_olson2003.py, band_mean) against closed
forms: a linear resonance sampled as the sweeps sample it, and a flat curve."""
import os
import sys

import numpy as np

ROOT = sys.argv[1]
sys.path.insert(0, os.path.join(ROOT, "apps"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validate_olson2003 as v  # noqa: E402


def resonance(f, fn=38.056, zeta=0.002):
    r = np.asarray(f) / fn
    return 1.0 / np.sqrt((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2)


failures = []
# The paper's beam (38.056 Hz, 0.2 % damping) on a 0.2 Hz grid with the undamped
# case's refinement at the peak: the closed-form mean by a 1e6-point trapezoid.
grid = np.unique(np.round(np.concatenate([np.arange(36.0, 40.01, 0.2), np.arange(37.95, 38.16, 0.025)]), 6))
exact = np.trapz(resonance(np.linspace(37, 38, 10 ** 6 + 1)), np.linspace(37, 38, 10 ** 6 + 1))
mean, se = v.band_mean(grid, resonance(grid), np.zeros(len(grid)))
# 1e-3: the interpolant's error, 3 % and 12 % for linear interpolation on the sweeps' grids;
# the parabola in f rather than f^2 and the 2001-point trapezoid leave ~5e-4.
if abs(mean / exact - 1) > 1e-3:
    failures.append(f"resonance: band mean {mean:.6g} against {exact:.6g} ({mean / exact - 1:+.2e})")
linear = np.trapz(np.interp(np.linspace(37, 38, 2001), grid, resonance(grid)), np.linspace(37, 38, 2001))
if abs(linear / exact - 1) < 10 * abs(mean / exact - 1):
    failures.append(f"resonance: linear interpolation {linear / exact - 1:+.2e} is not worse than {mean / exact - 1:+.2e}")
if se != 0.0:
    failures.append(f"resonance: exact points got a standard error {se}")
# A flat curve: mean and standard error are the points' (the weights sum to one).
flat = np.full(len(grid), 2.0)
mean, se = v.band_mean(grid, flat, np.full(len(grid), 0.1))
if abs(mean - 2.0) > 1e-12:
    failures.append(f"flat: band mean {mean}")
# Standard error of a weighted mean of independent points: between s / sqrt(n_in_band) (equal
# weights) and s (one point carrying everything).
inside = int(np.sum((grid >= 37) & (grid <= 38)))
if not 0.1 / np.sqrt(inside) * 0.99 < se < 0.1:
    failures.append(f"flat: standard error {se} outside ({0.1 / np.sqrt(inside):.3g}, 0.1)")
# A grid that does not span the band has no band mean.
if not np.isnan(v.band_mean(np.array([37.5, 38.5, 39.0]), np.ones(3))[0]):
    failures.append("a grid starting inside the band got a band mean")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
