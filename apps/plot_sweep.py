#!/usr/bin/python3
"""Plot the tip-displacement amplitude of pdamp sweeps against frequency, in the style of
Olson (2003), Figs. 4-7: one marker style per curve, amplitude in mm, frequency in Hz.

    apps/plot_sweep.py SWEEP.h5[=LABEL] [SWEEP.h5[=LABEL] ...] -o fig.png [--title T] [--accel]

A `both` sweep is drawn as two curves, increasing (filled markers) and decreasing (open); a
fresh sweep run from several starts as one curve per start (steady start solid, from rest and
thrown dashed with open markers), so that where a point has two branches both show. Each point
carries its standard error as an error bar of +-2 standard errors (fem/steady_state.h); points
that did not reach steady state are drawn with a grey ring; --paper-processing adds the
accelerometer amplitude of each curve (the paper's test processing), dotted. A prediction of
`pdamp predict` (the same layout, attribute method = predict) is drawn as a line with its band
shaded (the map's +-1 standard error), its decreasing branch dashed where it leaves the increasing
one, so that predicted and coupled curves share one figure. Used by
scripts/validate_olson2003.py and scripts/compare_models.py.
"""
import argparse
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")  # files only: CI and servers have no display
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = ["o", "s", "^", "v", "D", "P", "X", "*"]


def read_sweep(path):
    """The sweep datasets of a pdamp results file as numpy arrays, plus the sweep attributes."""
    with h5py.File(path, "r") as f:
        g = f["sweep"]
        data = {k: np.array(g[k]) for k in g.keys()}
        data["attrs"] = {k: (v.decode() if isinstance(v, bytes) else str(v)) for k, v in g.attrs.items()}
        data["commit"] = f.attrs.get("git_commit", b"?")
    return data


START_NAMES = {0: "steady start", 1: "from rest", 2: "thrown"}  # coupling/point_start.h (also sweep/start_codes)


def curves(data, accel=False):
    """(label suffix, frequency, amplitude, converged, direction, standard error, start) per curve,
    frequency ascending: a fresh sweep's points by start (steady, rest, thrown), a continuation's
    by direction (the standard error is zero for files written before it existed)."""
    amp = data["tip_amplitude_accel"] if accel else data["tip_amplitude"]
    se = data.get("tip_amplitude_stderr", np.zeros_like(amp))
    start = data.get("start", np.zeros_like(data["direction"]))
    fresh_starts = sorted(set(int(v) for v in start[data["direction"] == 0]))
    out = []
    keys = [(0, s) for s in fresh_starts] + [(1, None), (-1, None)]
    for d, st in keys:
        sel = data["direction"] == d
        if st is not None:
            sel = sel & (start == st)
        if not np.any(sel):
            continue
        if d != 0:
            suffix = " (increasing)" if d > 0 else " (decreasing)"
        else:
            suffix = "" if len(fresh_starts) == 1 else f" ({START_NAMES.get(st, st)})"
        order = np.argsort(data["frequency"][sel])
        out.append((suffix, data["frequency"][sel][order], amp[sel][order], data["converged"][sel][order], d,
                    se[sel][order], st))
    return out


def peak(frequency, amplitude):
    """Resonant frequency and amplitude of a curve: its largest point (a sweep refines its grid
    there until the peak is bracketed to a tenth of its half-power width, coupling/sweep_refinement.h)."""
    k = int(np.argmax(amplitude))
    return frequency[k], amplitude[k]


def peak_with_error(frequency, amplitude, stderr):
    """peak() with its standard error and the half-span between its neighbours (how well the
    grid brackets the peak frequency; NaN at an end of the grid)."""
    k = int(np.argmax(amplitude))
    bracket = 0.5 * (frequency[k + 1] - frequency[k - 1]) if 0 < k < len(frequency) - 1 else float("nan")
    return frequency[k], amplitude[k], float(stderr[k]), bracket


def is_prediction(data):
    return data["attrs"].get("method") == "predict"


def plot_prediction(ax, data, label):
    """A predicted file's increasing branch as a line with its band, and its decreasing branch,
    dashed, only where the two differ (where there is more than one stable response)."""
    up = data["direction"] > 0
    f, a = data["frequency"][up], data["tip_amplitude"][up]
    line = ax.plot(f, 1e3 * a, linewidth=1.2, label=label + " (predicted)")[0]
    ax.fill_between(f, 1e3 * data["tip_amplitude_low"][up], 1e3 * data["tip_amplitude_high"][up],
                    color=line.get_color(), alpha=0.25, linewidth=0)
    down = data["direction"] < 0
    fd, ad = data["frequency"][down], data["tip_amplitude"][down]
    same = len(fd) == len(f) and np.allclose(fd, f) and np.allclose(ad, a, rtol=1e-9, atol=0.0)
    if len(fd) and not same:
        ax.plot(fd, 1e3 * ad, color=line.get_color(), linewidth=1.2, linestyle="--",
                label=label + " (predicted, decreasing)")
    return float(np.max(np.concatenate([a, ad]))) if len(a) + len(ad) else 0.0


def plot(entries, output, title=None, accel=False, paper_processing=False, zoom=None):
    """One figure of the entries' curves; with paper_processing, each curve's accelerometer
    amplitude (tip acceleration RMS x sqrt 2 / omega^2, the paper's test processing) beside it,
    dotted, in the same colour; with zoom = (f0, f1), a second panel over that band. The
    amplitude axis ends at 1.25 x the largest amplitude: an error bar longer than that (a point
    far from steady) runs off it."""
    panels = 2 if zoom else 1
    fig, axes = plt.subplots(1, panels, figsize=(7 if panels == 1 else 11, 4.5), squeeze=False)
    top = 0.0
    for ax in axes[0]:
        for i, (path, label) in enumerate(entries):
            data = read_sweep(path)
            if is_prediction(data):
                top = max(top, plot_prediction(ax, data, label))
                continue
            accel_curves = curves(data, True)
            for c, (suffix, f, a, conv, d, se, st) in enumerate(curves(data, accel)):
                marker = MARKERS[i % len(MARKERS)]
                open_marker = d < 0 or (st is not None and st > 0)
                line = ax.errorbar(f, 1e3 * a, yerr=None if accel else 2e3 * se, marker=marker,
                                   linestyle="-" if st in (None, 0) else "--",
                                   linewidth=0.8, elinewidth=0.6, capsize=2,
                                   markerfacecolor="none" if open_marker else None, label=label + suffix)[0]
                if not np.all(conv):
                    ax.plot(f[conv == 0], 1e3 * a[conv == 0], linestyle="none", marker=marker,
                            markeredgecolor="grey", markerfacecolor="none", markersize=11)
                line.set_markersize(5)
                top = max(top, float(np.max(a)))
                if paper_processing and not accel:
                    fa, aa = accel_curves[c][1], accel_curves[c][2]
                    ax.plot(fa, 1e3 * aa, linestyle=":", linewidth=0.9, color=line.get_color())
                    top = max(top, float(np.max(aa)))
        ax.set_xlabel("frequency [Hz]")
        ax.grid(True, linewidth=0.3)
    for ax in axes[0]:
        ax.set_ylim(0.0, 1.25e3 * top)
    if zoom:
        axes[0][1].set_xlim(*zoom)
        axes[0][1].set_title(f"{zoom[0]:g}-{zoom[1]:g} Hz", fontsize=9)
    axes[0][0].set_ylabel(("tip amplitude from acceleration" if accel else "tip displacement amplitude (+-2 s.e.)")
                          + " [mm]")
    axes[0][0].legend(fontsize=7, title="dotted: accelerometer processing" if paper_processing and not accel else None,
                      title_fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweeps", nargs="+", help="sweep results file, optionally =LABEL")
    parser.add_argument("-o", "--output", required=True, help="PNG to write")
    parser.add_argument("--title", default=None)
    parser.add_argument("--accel", action="store_true", help="plot the accelerometer-processed amplitude")
    parser.add_argument("--paper-processing", action="store_true",
                        help="draw each curve's accelerometer-processed amplitude beside it (dotted)")
    parser.add_argument("--zoom", default="", metavar="F0:F1", help="a second panel over this band [Hz]")
    args = parser.parse_args(argv)
    entries = []
    for s in args.sweeps:
        path, _, label = s.partition("=")
        entries.append((path, label or path))
    try:
        zoom = tuple(float(x) for x in args.zoom.split(":")) if args.zoom else None
        plot(entries, args.output, args.title, args.accel, args.paper_processing, zoom)
    except (OSError, KeyError, ValueError) as e:
        print(f"plot_sweep.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
