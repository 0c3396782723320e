#!/usr/bin/python3
"""Plot the maps of `pdamp characterize`: the fill's apparent mass |M*|/m, its loss factor and
its dissipated power by mechanism against the acceleration level Gamma = A w^2 / g, one curve per
frequency and start (settled solid, thrown dashed with open markers), each point with +-2
standard errors.

    apps/plot_characterize.py MAP.h5[=LABEL] [MAP.h5[=LABEL] ...] -o fig.png [--title T]

The error of |M*| is propagated from those of Re M* and Im M* (first order); the loss factor
-Im M* / Re M* is drawn on a log axis where positive, and is ill-conditioned where Re M* nears 0
(docs/characterize/README.md). Prints one line per curve: its label and number of cells.
"""
import argparse

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")  # files only: CI and servers have no display
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = ["o", "s", "^", "v", "D", "P", "X", "*"]


def read_map(path):
    """The characterize datasets of a pdamp results file as numpy arrays."""
    with h5py.File(path, "r") as f:
        g = f["characterize"]
        return {k: np.array(g[k]) for k in g.keys()}


def curves(data):
    """(frequency, thrown) -> indices of its cells, in Gamma order."""
    out = {}
    for i in range(len(data["gamma"])):
        out.setdefault((float(data["frequency"][i]), bool(data["thrown"][i])), []).append(i)
    return {k: sorted(v, key=lambda i: data["gamma"][i]) for k, v in sorted(out.items())}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("maps", nargs="+", help="MAP.h5 or MAP.h5=LABEL")
    ap.add_argument("-o", "--output", required=True, help="PNG file")
    ap.add_argument("--title", default="")
    args = ap.parse_args()

    fig, (ax_m, ax_eta, ax_p) = plt.subplots(1, 3, figsize=(15, 4.5))
    n = 0
    for spec in args.maps:
        path, _, label = spec.partition("=")
        data = read_map(path)
        for (f, thrown), idx in curves(data).items():
            g = data["gamma"][idx]
            re, im = data["apparent_mass_re"][idx], data["apparent_mass_im"][idx]
            sre, sim = data["apparent_mass_re_stderr"][idx], data["apparent_mass_im_stderr"][idx]
            mag = np.hypot(re, im)
            smag = np.sqrt((re * sre) ** 2 + (im * sim) ** 2) / np.maximum(mag, 1e-300)
            eta, seta = data["loss_factor"][idx], data["loss_factor_stderr"][idx]
            name = f"{label + ', ' if label else ''}{f:g} Hz, {'thrown' if thrown else 'settled'}"
            marker = MARKERS[n % len(MARKERS)]
            style = dict(marker=marker, linestyle="--" if thrown else "-", capsize=2,
                         markerfacecolor="none" if thrown else None)
            ax_m.errorbar(g, mag, yerr=2 * np.nan_to_num(smag), label=name, **style)
            positive = eta > 0
            ax_eta.errorbar(g[positive], eta[positive], yerr=2 * np.nan_to_num(seta[positive]), label=name, **style)
            line = ax_p.errorbar(g, data["power"][idx], yerr=2 * np.nan_to_num(data["power_stderr"][idx]),
                                 label=name + ": total", **style)
            colour = line[0].get_color()
            for key, dash in (("power_normal", ":"), ("power_friction_pp", "-."), ("power_friction_pw", (0, (1, 3)))):
                ax_p.plot(g, data[key][idx], color=colour, linestyle=dash, linewidth=1,
                          label=f"{name}: {key.replace('power_', '').replace('_', ' ')}")
            print(f"{name}: {len(idx)} cells")
            n += 1
    ax_m.set_ylabel("|M*| / m")
    ax_eta.set_ylabel("loss factor -Im M* / Re M*")
    ax_eta.set_yscale("log")
    ax_p.set_ylabel("dissipated power [W]")
    ax_p.set_yscale("log")
    for ax in (ax_m, ax_eta, ax_p):
        ax.set_xlabel("Gamma = A w^2 / g")
        ax.grid(True, alpha=0.3)
    ax_m.legend(fontsize=7)
    ax_p.legend(fontsize=6, ncol=2)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)


if __name__ == "__main__":
    main()
