#!/usr/bin/python3
"""Plot the tip-displacement amplitude of pdamp sweeps against frequency, in the style of
Olson (2003), Figs. 4-7: one marker style per curve, amplitude in mm, frequency in Hz.

    apps/plot_sweep.py SWEEP.h5[=LABEL] [SWEEP.h5[=LABEL] ...] -o fig.png [--title T] [--accel]

A `both` sweep is drawn as two curves, increasing (filled markers) and decreasing (open).
Each point carries its standard error as an error bar of +-2 standard errors (batch means of
the cycle amplitudes, README "Frequency points"); points that did not reach steady state are
drawn with a grey ring. Used by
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


def curves(data, accel=False):
    """(label suffix, frequency, amplitude, converged, direction, standard error) per direction,
    frequency ascending (the standard error is zero for files written before it existed)."""
    amp = data["tip_amplitude_accel"] if accel else data["tip_amplitude"]
    se = data.get("tip_amplitude_stderr", np.zeros_like(amp))
    out = []
    for d, suffix in ((0, ""), (1, " (increasing)"), (-1, " (decreasing)")):
        sel = data["direction"] == d
        if not np.any(sel):
            continue
        order = np.argsort(data["frequency"][sel])
        out.append((suffix, data["frequency"][sel][order], amp[sel][order], data["converged"][sel][order], d,
                    se[sel][order]))
    return out


def peak(frequency, amplitude):
    """Resonant frequency and amplitude: the largest sample refined by a parabola through it and
    its neighbours (on a uniform grid); the sample itself at an end of the grid."""
    k = int(np.argmax(amplitude))
    if 0 < k < len(amplitude) - 1:
        a0, a1, a2 = amplitude[k - 1 : k + 2]
        f0, f1, f2 = frequency[k - 1 : k + 2]
        denom = a0 - 2 * a1 + a2
        if denom < 0 and abs(f2 - f1 - (f1 - f0)) < 1e-9 * f1:
            s = 0.5 * (a0 - a2) / denom
            return f1 + s * (f1 - f0), a1 - 0.25 * (a0 - a2) * s
    return frequency[k], amplitude[k]


def peak_with_error(frequency, amplitude, stderr):
    """peak() and the standard error of its amplitude, propagated linearly from the points'
    (independent runs: fresh points share only the settled start bed)."""
    f0, a0 = peak(frequency, amplitude)
    var = 0.0
    for i in range(len(amplitude)):
        if stderr[i] > 0:
            h = 1e-6 * max(abs(amplitude[i]), 1e-30)
            bumped = np.array(amplitude, dtype=float)
            bumped[i] += h
            var += ((peak(frequency, bumped)[1] - a0) / h * stderr[i]) ** 2
    return f0, a0, float(np.sqrt(var))


def plot(entries, output, title=None, accel=False):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, (path, label) in enumerate(entries):
        data = read_sweep(path)
        for suffix, f, a, conv, d, se in curves(data, accel):
            marker = MARKERS[i % len(MARKERS)]
            line = ax.errorbar(f, 1e3 * a, yerr=None if accel else 2e3 * se, marker=marker, linestyle="-",
                               linewidth=0.8, elinewidth=0.8, capsize=2,
                               markerfacecolor="none" if d < 0 else None, label=label + suffix)[0]
            if not np.all(conv):
                ax.plot(f[conv == 0], 1e3 * a[conv == 0], linestyle="none", marker=marker,
                        markeredgecolor="grey", markerfacecolor="none", markersize=11)
            line.set_markersize(5)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(("tip amplitude from acceleration" if accel else "tip displacement amplitude (+-2 s.e.)") + " [mm]")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweeps", nargs="+", help="sweep results file, optionally =LABEL")
    parser.add_argument("-o", "--output", required=True, help="PNG to write")
    parser.add_argument("--title", default=None)
    parser.add_argument("--accel", action="store_true", help="plot the accelerometer-processed amplitude")
    args = parser.parse_args(argv)
    entries = []
    for s in args.sweeps:
        path, _, label = s.partition("=")
        entries.append((path, label or path))
    try:
        plot(entries, args.output, args.title, args.accel)
    except (OSError, KeyError) as e:
        print(f"plot_sweep.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
