#!/usr/bin/python3
"""The fill's loss as the coupled beam saw it, point by point, against the map's at the same
level: where a coupled point's fill is on an orbit the map's start does not reach.

    scripts/fill_memory.py --map MAP.h5 SWEEP.h5[=LABEL] [SWEEP.h5[=LABEL] ...] -o FIG.png
                           [--frequencies FMIN:FMAX] [--gamma-max G]

A fill dissipating E per cycle in a cavity moving with amplitude A at w has
-Im M*/m = E / (pi w^2 A^2 m) (the map's P = -1/2 w^3 A^2 m Im M*, E = P 2 pi / w). For each
point of the sweeps (lumped: the cavity moves as the tip) A is its tip amplitude, Gamma =
A w^2 / g, and E its fill's dissipation per cycle (normal and both frictions); the map's
cells give -Im M*/m +- 2 standard errors per start. The points are coloured by their regime
(ride-along, bouncing) and drawn over the map; FMIN:FMAX (default the map's reach, 36.1-39.9 Hz
for a 38 Hz map) keeps the points whose frequency the map stands for.

Prints, per sweep, the bouncing points below Gamma 1 (a fill off the floor where the settled
map's rests) with their level and loss, and the map's loss at that level.
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "apps"))
import plot_sweep  # noqa: E402
from plot_characterize import read_map  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G = 9.80665
RIDE_ALONG, BOUNCING = 1, 2  # sweep/regime_codes


def coupled_loss(data, fill_mass, frequencies):
    """Gamma, -Im M*/m and regime of each point of a sweep file inside `frequencies`."""
    f = data["frequency"]
    w = 2.0 * math.pi * f
    a = data["tip_amplitude"]
    e = data["dissipated_per_cycle_normal"] + data["dissipated_per_cycle_friction_pp"] + \
        data["dissipated_per_cycle_friction_pw"]
    keep = (f >= frequencies[0]) & (f <= frequencies[1]) & (a > 0.0)
    gamma = a * w ** 2 / G
    loss = e / (math.pi * w ** 2 * a ** 2 * fill_mass)
    return gamma[keep], loss[keep], data["regime"][keep], f[keep]


def map_loss(cells):
    """(start name) -> Gamma, -Im M*/m, its standard error, in Gamma order."""
    out = {}
    for thrown in (False, True):
        sel = cells["thrown"] == thrown
        if not np.any(sel):
            continue
        order = np.argsort(cells["gamma"][sel])
        out["thrown" if thrown else "settled"] = (cells["gamma"][sel][order], -cells["apparent_mass_im"][sel][order],
                                                   cells["apparent_mass_im_stderr"][sel][order])
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--map", required=True)
    parser.add_argument("sweeps", nargs="+", metavar="SWEEP.h5[=LABEL]")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--frequencies", default=None, metavar="FMIN:FMAX")
    parser.add_argument("--gamma-max", type=float, default=3.0, help="the chart's Gamma axis ends here")
    args = parser.parse_args(argv)
    cells = read_map(args.map)
    fill_mass = float(cells["fill_mass"][0])
    f_map = float(np.mean(cells["frequency"]))
    reach = (0.95 * f_map, 1.05 * f_map)
    if args.frequencies:
        reach = tuple(float(x) for x in args.frequencies.split(":"))
    curves = map_loss(cells)
    fig, ax = plt.subplots(figsize=(7, 4.8))
    for name, (g, loss, se) in curves.items():
        ax.errorbar(g, loss, yerr=2 * se, linestyle="-" if name == "settled" else "--", marker="o", markersize=3,
                    capsize=2, color="k" if name == "settled" else "0.55",
                    markerfacecolor="k" if name == "settled" else "none", label=f"map, {name} start")
    for s, entry in enumerate(args.sweeps):
        path, _, label = entry.partition("=")
        label = label or os.path.basename(path)
        g, loss, regime, f = coupled_loss(plot_sweep.read_sweep(path), fill_mass, reach)
        for code, name, marker in ((RIDE_ALONG, "riding", "x"), (BOUNCING, "bouncing", "o")):
            sel = regime == code
            if np.any(sel):
                ax.plot(g[sel], np.maximum(loss[sel], 1e-4), linestyle="none", marker=marker, color=f"C{s}",
                        markersize=9 - 3 * s if s < 2 else 4, markerfacecolor="none", label=f"{label}: {name}")
        low = (regime == BOUNCING) & (g < 1.0)
        print(f"{label}: {len(g)} points in {reach[0]:g}-{reach[1]:g} Hz, {int(np.sum(low))} bouncing below Gamma 1")
        for k in np.flatnonzero(low):
            settled = curves.get("settled")
            at = float(np.interp(g[k], settled[0], settled[1])) if settled else float("nan")
            print(f"  {f[k]:.4f} Hz: Gamma {g[k]:.3f}, -Im M*/m {loss[k]:.4f} (settled map there {at:.4f})")
    ax.set_yscale("log")
    ax.set_ylim(1e-4, None)
    ax.set_xlim(0.0, args.gamma_max)
    ax.set_xlabel("cavity acceleration amplitude Gamma = A w^2 / g")
    ax.set_ylabel("-Im M* / m (points at or below 1e-4 drawn at 1e-4)")
    ax.set_title(f"fill loss: coupled points ({reach[0]:g}-{reach[1]:g} Hz) against the map at {f_map:g} Hz",
                 fontsize=9)
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
