#!/usr/bin/python3
"""Speed against accuracy: work-precision charts and measured stability limits.

    pdamp study speed-accuracy [--quick] [--parts a,b,c,d] [--out docs/speed-accuracy]
    scripts/speed_accuracy.py --pdamp build/apps/pdamp [same options]

Parts: (a) single impacts against dt (scripts/sa/impacts.py); (b) the shaken cavity's power
against dt, by ensembles (scripts/sa/shaken.py); (c) the coupled beam against the structure
model and dt (scripts/sa/beam.py); (d) the neighbour skin against cost
(scripts/sa/skin.py); (e) where the methods fail: DEM step limits and failure modes, the
structures' measured step limits, multi-rate coupling (scripts/sa/stability.py); (f) what auto
chooses for the validation cases and what it costs (scripts/sa/auto_cost.py); (g) the coupled
point's tip amplitude against dt, the calibration of time/dt = auto (scripts/sa/answer_step.py). Each part writes its PNGs, its
data (JSON) and a markdown table into --out; README.md there lists what was run, with the
commands and the wall time. --quick runs a subset of each part (fewer steps and speeds), the
full set states its time in the README.
"""
import argparse
import datetime
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from sa import answer_step, auto_cost, beam, common, impacts, shaken, skin, stability  # noqa: E402

PARTS = {"a": impacts, "b": shaken, "c": beam, "d": skin, "e": stability, "f": auto_cost, "g": answer_step}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pdamp", default=os.path.join(common.ROOT, "build", "apps", "pdamp"))
    ap.add_argument("--quick", action="store_true", help="a subset of each part, under 10 minutes on 2 cores")
    ap.add_argument("--parts", default=",".join(PARTS), help="comma-separated parts to run (%s)" % ",".join(PARTS))
    ap.add_argument("--out", default=os.path.join(common.ROOT, "docs", "speed-accuracy"))
    ap.add_argument("--replot", action="store_true",
                    help="redraw the charts and tables of --parts from their JSON in --out, running nothing")
    a = ap.parse_args()
    parts = [p.strip() for p in a.parts.split(",") if p.strip()]
    for p in parts:
        if p not in PARTS:
            print("speed_accuracy.py: --parts = %s: unknown part %s (known: %s)" % (a.parts, p, ",".join(PARTS)),
                  file=sys.stderr)
            sys.exit(2)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(a.out, exist_ok=True)
    for p in parts:
        module = PARTS[p]
        name = module.__name__.split(".")[-1]
        if a.replot:
            with open(os.path.join(a.out, "%s.json" % name)) as f:
                data = json.load(f)
            rows, seconds, quick, day = data["rows"], data["wall_time_s"], data["quick"], data.get("date", "date not recorded")
        else:
            start = time.time()
            rows = module.run(a.pdamp, a.quick)
            seconds, quick, day = time.time() - start, a.quick, datetime.date.today().isoformat()
            common.write_json(os.path.join(a.out, "%s.json" % name),
                              {"quick": quick, "wall_time_s": seconds, "date": day, "rows": rows})
        module.plot(rows, a.out, plt)
        with open(os.path.join(a.out, "%s.md" % name), "w") as f:
            f.write("%s: %s run, %.0f s of wall time (%s).\n\n" % (
                module.__doc__.strip().splitlines()[0].rstrip("."), "quick" if quick else "full", seconds, day))
            f.write(module.table(rows))
        print("part (%s): %.0f s" % (p, seconds))


if __name__ == "__main__":
    main()
