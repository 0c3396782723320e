#!/usr/bin/python3
"""Compare two maps of `pdamp characterize` cell by cell: what a change of step, start or
seed does to the answer, in the maps' own errors.

    apps/compare_maps.py REFERENCE.h5 OTHER.h5 [--gamma GMIN:GMAX]

Cells are matched by (Gamma, frequency, start); those in one map only are counted and left
out. Per cell: M*/m of each, the differences of Re and Im M*/m in combined standard errors
(z), and |M*(other) - M*(reference)| / |M*(reference)|. Then the largest |z| and relative
difference, and the mean of z with its standard error over the cells: a step that biases
every cell one way shows in that mean before it shows in any one cell. A cell whose error is
zero (a fill riding along exactly as its own mass) has z = 0 where the two agree exactly and
is otherwise left out of the z columns.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_characterize import read_map  # noqa: E402


def cells(data):
    """(gamma, frequency, thrown) -> index."""
    return {(round(float(g), 9), round(float(f), 9), bool(t)): i
            for i, (g, f, t) in enumerate(zip(data["gamma"], data["frequency"], data["thrown"]))}


def z_of(a, sa, b, sb):
    s = math.hypot(sa, sb)
    if s > 0.0:
        return (b - a) / s
    return 0.0 if a == b else float("nan")


def compare(reference, other, gamma_range=None):
    """Rows (key, M*_ref, M*_other, z_re, z_im, relative) for the cells of both maps, and the
    number of cells in one map only."""
    ra, rb = cells(reference), cells(other)
    shared = sorted(set(ra) & set(rb))
    if gamma_range is not None:
        shared = [k for k in shared if gamma_range[0] <= k[0] <= gamma_range[1]]
    rows = []
    for key in shared:
        i, j = ra[key], rb[key]
        ma = complex(reference["apparent_mass_re"][i], reference["apparent_mass_im"][i])
        mb = complex(other["apparent_mass_re"][j], other["apparent_mass_im"][j])
        z_re = z_of(ma.real, reference["apparent_mass_re_stderr"][i], mb.real, other["apparent_mass_re_stderr"][j])
        z_im = z_of(ma.imag, reference["apparent_mass_im_stderr"][i], mb.imag, other["apparent_mass_im_stderr"][j])
        rows.append((key, ma, mb, z_re, z_im, abs(mb - ma) / abs(ma)))
    return rows, len(set(ra) ^ set(rb))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reference")
    parser.add_argument("other")
    parser.add_argument("--gamma", default=None, metavar="GMIN:GMAX")
    args = parser.parse_args(argv)
    gamma_range = None
    if args.gamma is not None:
        try:
            gamma_range = tuple(float(x) for x in args.gamma.split(":"))
            if len(gamma_range) != 2 or not gamma_range[0] <= gamma_range[1]:
                raise ValueError
        except ValueError:
            print(f"compare_maps.py: error: --gamma = {args.gamma}: expected GMIN:GMAX", file=sys.stderr)
            return 2
    for path in (args.reference, args.other):
        if not os.path.isfile(path):
            print(f"compare_maps.py: error: {path}: no such file", file=sys.stderr)
            return 2
    rows, unmatched = compare(read_map(args.reference), read_map(args.other), gamma_range)
    if not rows:
        print("compare_maps.py: error: the maps share no cell", file=sys.stderr)
        return 2
    print(f"{'Gamma':>7} {'f [Hz]':>7} {'start':>7} {'reference M*/m':>18} {'other M*/m':>18} "
          f"{'z Re':>6} {'z Im':>6} {'|dM*|/|M*|':>10}")
    for (g, f, thrown), ma, mb, z_re, z_im, rel in rows:
        print(f"{g:7.3f} {f:7.2f} {'thrown' if thrown else 'settled':>7} {ma.real:+8.4f}{ma.imag:+8.4f}i "
              f"{mb.real:+8.4f}{mb.imag:+8.4f}i {z_re:+6.1f} {z_im:+6.1f} {100 * rel:9.2f}%")
    z = np.array([r[3] for r in rows] + [r[4] for r in rows])
    z = z[np.isfinite(z)]
    rel = np.array([r[5] for r in rows])
    k = int(np.argmax(rel))
    print(f"{len(rows)} cells ({unmatched} in one map only): largest |z| {np.max(np.abs(z)):.1f}, "
          f"mean z {np.mean(z):+.2f} +- {np.std(z, ddof=1) / math.sqrt(len(z)) if len(z) > 1 else float('nan'):.2f}, "
          f"largest |dM*|/|M*| {100 * rel[k]:.2f} % at Gamma {rows[k][0][0]:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
