#!/usr/bin/python3
"""The same case on several structure models, overlaid: lumped against continuum answers.

    scripts/compare_models.py CASE.prm [--models lumped,eb-modal,solid-modal] [--set S/K=V ...]
                              [--frequencies LIST] [--second-mode] [--ranks N] [--out DIR]

Each model sweeps the case's sweep/frequencies; DIR/compare_<case>.png overlays the curves and
DIR/compare_<case>.md tabulates each curve's resonance and peak (the largest point of the grid the
sweep refines at its peak) and their differences from the first model's. With --second-mode a second sweep on
the continuum models only (the lumped model has one mode) covers the second bending mode
(sweep/frequencies of --mode2-frequencies, default around the EB beam's 239.3 Hz with the
empty cavity), written as DIR/compare_<case>_mode2.{png,md}.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "apps"))
sys.path.insert(0, HERE)
import plot_sweep  # noqa: E402
from sweep_runner import run_sweep  # noqa: E402


def compare(args, case, models, settings, tag, title):
    rows, commands = [], []
    entries = []
    for model in models:
        output = os.path.join(args.out, f"{case}{tag}_{model}.h5")
        wall, cmd = run_sweep(args.pdamp, args.case, output, settings + [f"structure/model={model}"], args.ranks)
        commands.append(cmd)
        entries.append((output, model))
        data = plot_sweep.read_sweep(output)
        for suffix, f, a, conv, *_ in plot_sweep.curves(data):
            fp, ap = plot_sweep.peak(f, a)
            rows.append((model + suffix, fp, ap, len(f), int(conv.sum()), wall))
        print(f"{model:12s} {wall:8.1f} s", flush=True)
    plot_sweep.plot(entries, os.path.join(args.out, f"compare_{case}{tag}.png"), title)
    with open(os.path.join(args.out, f"compare_{case}{tag}.md"), "w") as t:
        t.write(f"{title}\n\n| model | resonance [Hz] | peak [mm] | resonance vs {rows[0][0]} | peak vs {rows[0][0]} "
                "| points (steady) | wall s |\n|---|---|---|---|---|---|---|\n")
        for name, fp, ap, n, conv, wall in rows:
            t.write(f"| {name} | {fp:.3f} | {1e3 * ap:.4f} | {100 * (fp / rows[0][1] - 1):+.3f} % | "
                    f"{100 * (ap / rows[0][2] - 1):+.2f} % | {n} ({conv}) | {wall:.0f} |\n")
        t.write("\nCommands:\n\n" + "".join(f"    {c}\n" for c in commands))
    print(open(os.path.join(args.out, f"compare_{case}{tag}.md")).read())


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", help="case file (.prm)")
    parser.add_argument("--models", default="lumped,eb-modal,solid-modal", help="comma-separated structure models")
    parser.add_argument("--set", action="append", default=[], help="override passed to every sweep")
    parser.add_argument("--frequencies", default=None,
                        help="sweep/frequencies of the first-mode sweep (default: the case's); cover every model's peak")
    parser.add_argument("--second-mode", action="store_true", help="also sweep the second bending mode")
    parser.add_argument("--mode2-frequencies", default="234:238.5:0.5, 238.8:239.8:0.1, 240:245:0.5")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks per sweep")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "compare"))
    parser.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    args = parser.parse_args(argv)
    if not os.path.isfile(args.case):
        print(f"compare_models.py: error: CASE.prm {args.case}: no such file", file=sys.stderr)
        return 2
    models = [m for m in args.models.split(",") if m]
    os.makedirs(args.out, exist_ok=True)
    case = os.path.splitext(os.path.basename(args.case))[0]
    first = list(args.set) + ([f"sweep/frequencies={args.frequencies}"] if args.frequencies else [])
    compare(args, case, models, first, "", f"{case}: first bending mode on {', '.join(models)}")
    if args.second_mode:
        continuum = [m for m in models if m != "lumped"]
        if not continuum:
            print("compare_models.py: error: --second-mode needs a continuum model in --models", file=sys.stderr)
            return 2
        compare(args, case, continuum, list(args.set) + [f"sweep/frequencies={args.mode2_frequencies}"], "_mode2",
                f"{case}: second bending mode on {', '.join(continuum)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
