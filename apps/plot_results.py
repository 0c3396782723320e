#!/usr/bin/python3
"""Plot datasets of a pdamp results file (HDF5) against one another, units on the axes.

    apps/plot_results.py RESULTS.h5 --x series/time --y series/wall_force_z [--y ...] -o out.png

Every pdamp dataset carries a `units` attribute; the axis labels show it. The title gives the
command and git commit the file was made with, so a figure can always be traced to its run.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only: CI and servers have no display
import matplotlib.pyplot as plt  # noqa: E402


def label(dataset):
    units = dataset.attrs.get("units", "?")
    if isinstance(units, bytes):
        units = units.decode()
    return f"{dataset.name.lstrip('/')} [{units}]"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="pdamp results file (.h5)")
    parser.add_argument("--x", required=True, help="dataset on the horizontal axis")
    parser.add_argument("--y", required=True, action="append", help="dataset(s) on the vertical axis")
    parser.add_argument("--logy", action="store_true", help="logarithmic vertical axis")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    args = parser.parse_args(argv)

    with h5py.File(args.results, "r") as f:
        for name in [args.x] + args.y:
            if name not in f:
                sys.exit(f"plot_results: error: {args.results} has no dataset '{name}'")
        x = f[args.x]
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
        for name in args.y:
            ax.plot(x[()], f[name][()], label=label(f[name]))
        ax.set_xlabel(label(x))
        ax.set_ylabel(label(f[args.y[0]]) if len(args.y) == 1 else "see legend")
        if args.logy:
            ax.set_yscale("log")
        if len(args.y) > 1:
            ax.legend()
        commit = f.attrs.get("git_commit", "unknown")
        commit = commit.decode() if isinstance(commit, bytes) else commit
        ax.set_title(f"pdamp {f.attrs.get('command', '')}  ({commit[:10]})", fontsize=9)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.output)
    print(f"plot_results: wrote {args.output}")


if __name__ == "__main__":
    main(sys.argv[1:])
