#!/usr/bin/python3
"""Whether two pdamp results files hold the same numbers, bit for bit.

Usage: compare_results.py A.h5 B.h5 [--ignore NAME ...]

Every dataset and attribute of A must be in B and the other way round, with equal shape, type
and every value equal as stored (NaN equal to NaN at the same place), except what differs between
two runs of one computation by its nature: the wall-clock and CPU figures (any dataset or
attribute whose name contains `wall`, `us_per_step` or `cpu`), the creation time and the
command line (a restart has `--restart` in it), and the names given with --ignore (matched as
substrings of the full path). Prints `equal (N datasets)` and exits 0, or the first differences
and exits 1.
"""
import sys

import h5py
import numpy

NATURALLY_DIFFERENT = ("wall", "us_per_step", "cpu", "created_utc", "command_line")


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    a_path, b_path = argv[1], argv[2]
    ignored = list(NATURALLY_DIFFERENT)
    if "--ignore" in argv:
        ignored += argv[argv.index("--ignore") + 1:]

    def skipped(name):
        return any(part in name for part in ignored)

    def contents(f):
        items = {}

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and not skipped(name):
                items["dataset " + name] = obj[()]
            for key, value in obj.attrs.items():
                if not skipped(name + "@" + key):
                    items["attribute " + name + "@" + key] = value

        for key, value in f.attrs.items():
            if not skipped("@" + key):
                items["attribute @" + key] = value
        f.visititems(visit)
        return items

    with h5py.File(a_path, "r") as fa, h5py.File(b_path, "r") as fb:
        a, b = contents(fa), contents(fb)
    differences = []
    for name in sorted(set(a) | set(b)):
        if name not in a or name not in b:
            differences.append(name + ": only in " + (a_path if name in a else b_path))
            continue
        x, y = numpy.asarray(a[name]), numpy.asarray(b[name])
        if x.shape != y.shape or x.dtype != y.dtype:
            differences.append("%s: shape/type %s %s against %s %s" % (name, x.shape, x.dtype, y.shape, y.dtype))
        elif x.dtype.kind == "f":
            same = (x == y) | (numpy.isnan(x) & numpy.isnan(y))
            if not numpy.all(same):
                k = numpy.flatnonzero(~numpy.ravel(same))
                differences.append("%s: %d of %d values differ, first at %d: %r against %r"
                                   % (name, k.size, x.size, k[0], numpy.ravel(x)[k[0]], numpy.ravel(y)[k[0]]))
        elif not numpy.array_equal(x, y):
            differences.append("%s: %r against %r" % (name, a[name], b[name]))
    n_datasets = sum(1 for name in a if name.startswith("dataset "))
    if differences:
        print("\n".join(differences[:20]))
        return 1
    print("equal (%d datasets)" % n_datasets)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
