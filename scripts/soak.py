#!/usr/bin/python3
"""Soak: two long runs, checked for a drifting energy ledger, escaping spheres and growing memory.

    scripts/soak.py [--quick] [--parts shake,coupled] [--out results/soak] [--pdamp build/apps/pdamp]

Parts (run one after the other, never at once: each is one core):

- shake: the peers' shaken 512-sphere cavity (apps/cases/peers/shake_fill512.prm: hertz-mindlin,
  (1 - cos) at 5 g, 40 Hz, a granular gas) for 1e8 steps of shaking (--quick: 1e6): shake/duration
  = steps x dt, with dt read from a probe run's `--json` (`dt_s`) and the run's `steps` checked
  against settling + shaking afterwards. `-o` writes the series every duration/5000 (the ledger:
  `series/energy_residual`, `work_walls`, `kinetic`, the three dissipations) and two particle
  snapshots only (shake/snapshot_interval = settle + duration: the start and the last step).
- coupled: the 64 x 1.59 mm damper at 400mV (apps/cases/olson2003/spheres64_400mV.prm: the fill
  bounces, above 1 g, at this level; docs/olson2003/README.md) on the lumped structure at 37.5 Hz (the
  added-mass resonance) for 100 s of drive (--quick: 1 s): `pdamp run --set drive/frequency=37.5
  --set time/min=T --set time/max=T -o`. `run -o` writes no ledger series (only tip
  displacement, acceleration, drive force and the last 5 cycles' snapshots), so the ledger is read
  at three times from three runs of the same (deterministic) trajectory: 1 %, 10 % and 100 % of T.
  That the short runs are prefixes of the long one is checked: their tip-displacement series
  must equal the long run's first samples bit for bit.

Checks (each printed with its figure; a failed one exits 1 with one line naming it):

- ledger: turnover(t) = |work in| + dissipated (shake: wall work + the three dissipations;
  coupled: drive work + structural, normal and both friction dissipations), cumulative. Figures:
  the largest |residual| in the first and in the last tenth of the run relative to the final
  turnover (and the first tenth's relative to the turnover at its end), the largest
  |residual(t)| / turnover(t) over the run, and the linear trend of the residual against time
  over the whole run relative to the final turnover (slope x run length / turnover). Limits:
  |residual(t)| / turnover(t) <= 1e-3 (the test suite's bound for shaken and coupled runs), the
  last tenth's |residual| and the trend <= 1e-4 of the final turnover (the run-time ledger
  guard's allowance for a leak, dem/ledger_guard.h).
- escape: the program stops with exit 1 and "left the cavity" when a sphere does; besides, the
  last snapshot's sphere centres must lie inside the cavity, and no sphere may overlap a wall by
  more than 10 % of its radius (the run-time overlap guard's limit). The cavity centre: shake
  (0, 0, series/cavity_z at the snapshot's time); coupled (lumped model, no rotation):
  (beam/length - cavity/setback, 0, beam/thickness/2 + cavity/offset + tip displacement
  interpolated in the series at the snapshot's time); half sizes from cavity/length (x), width
  (y), height (z) of the file's `parameters`.
- memory: VmRSS of the pdamp process from /proc/PID/status every --rss-interval seconds. RSS at
  10 %, 50 % and 100 % of the run's wall time (the first sample at or after 10 % and 50 %, the last
  sample before exit) and the growth from
  10 % to 100 %. Allowance: what the run keeps legitimately growing, at twice its size for
  std::vector's doubling, plus 8 MiB of slack (allocator, and the HDF5 library's caches when
  the results file is written at the end, which the last sample may catch): shake, samples x (12 doubles + 1 int)
  + snapshots x spheres x 6 doubles; coupled, samples x 4 doubles + cycles x 300 bytes (each
  cycle's energies and its steady-state fit). Growth above the allowance fails.

Writes into --out: each run's .h5 (and .xdmf), pdamp's JSON (*.json), its stderr (*.stderr), the
RSS samples (rss_*.json) and soak.json, the figures of every check.
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHAKE_CASE = "apps/cases/peers/shake_fill512.prm"
COUPLED_CASE = "apps/cases/olson2003/spheres64_400mV.prm"
COUPLED_FREQUENCY = 37.5
SHAKE_SAMPLES = 5000
# Allocator slack plus the HDF5 library's caches, allocated when the results file is written in
# the run's last moments, which the last RSS sample can fall into (+3.2 MiB in the last 0.2 s
# of the 1 s coupled run, 2026-12-18).
SLACK_BYTES = 8 * 1024 * 1024
BYTES_PER_CYCLE = 300
LIMIT_REL_RESIDUAL = 1e-3
LIMIT_LEAK = 1e-4
LIMIT_WALL_OVERLAP = 0.1


def say(*args):
    print(*args, flush=True)


def rss_status(pid):
    """VmRSS and VmHWM of a process [bytes], None once it is gone."""
    try:
        with open("/proc/%d/status" % pid) as f:
            fields = dict(line.split(":", 1) for line in f if ":" in line)
    except OSError:
        return None
    try:
        return (int(fields["VmRSS"].split()[0]) * 1024, int(fields["VmHWM"].split()[0]) * 1024)
    except (KeyError, ValueError):
        return None  # a zombie has no Vm lines


def run_pdamp(argv, stem, out, rss_interval, label):
    """Runs pdamp with stdout -> stem.json, stderr -> stem.stderr, sampling its RSS.
    Returns (rc, wall_s, summary dict or None, stderr text, rss samples [(t_s, rss, hwm)])."""
    json_path = os.path.join(out, stem + ".json")
    err_path = os.path.join(out, stem + ".stderr")
    say("  $ " + " ".join(argv))
    samples = []
    with open(json_path, "w") as fo, open(err_path, "w") as fe:
        start = time.monotonic()
        child = subprocess.Popen(argv, stdout=fo, stderr=fe, cwd=ROOT)
        next_note = 60.0
        while child.poll() is None:
            s = rss_status(child.pid)
            t = time.monotonic() - start
            if s is not None:
                samples.append((t, s[0], s[1]))
            if t >= next_note:
                say("    %s: %.0f s, RSS %.1f MiB" % (label, t, (samples[-1][1] if samples else 0) / 2**20))
                next_note += 60.0
            try:
                child.wait(timeout=rss_interval)
            except subprocess.TimeoutExpired:
                pass
        wall = time.monotonic() - start
    with open(err_path) as f:
        err = f.read()
    summary = None
    try:
        with open(json_path) as f:
            text = f.read().strip()
        if text:
            summary = json.loads(text)
    except (OSError, ValueError):
        summary = None
    with open(os.path.join(out, "rss_%s.json" % stem), "w") as f:
        json.dump({"interval_s": rss_interval, "samples": [{"t_s": t, "rss_bytes": r, "hwm_bytes": h}
                                                          for t, r, h in samples]}, f)
    return child.returncode, wall, summary, err, samples


def parameters_of(h5):
    """The results file's effective parameter set as {"section/key": text}."""
    text = h5.attrs["parameters"]
    if isinstance(text, bytes):
        text = text.decode()
    values, section = {}, []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line.startswith("subsection "):
            section.append(line.split(None, 1)[1].strip())
        elif line == "end":
            section.pop()
        elif line.startswith("set ") and "=" in line:
            key, value = line[4:].split("=", 1)
            values["/".join(section + [key.strip()])] = value.strip()
    return values


def memory_figures(samples, allowance_bytes, strict_bytes=0):
    """RSS at 10/50/100 % of the wall time and the growth 10 -> 100 %, against the allowance."""
    if not samples:
        return {"rss_samples": 0}
    t_end = samples[-1][0]

    def at(fraction):  # the first sample at or after this fraction of the run's wall time
        return next(s for s in samples if s[0] >= fraction * t_end)

    s10, s50, s100 = at(0.1), at(0.5), samples[-1]
    growth = s100[1] - s10[1]
    return {"rss_samples": len(samples),
            "rss_10pct_mib": s10[1] / 2**20, "rss_10pct_at_s": s10[0],
            "rss_50pct_mib": s50[1] / 2**20, "rss_50pct_at_s": s50[0],
            "rss_100pct_mib": s100[1] / 2**20, "rss_100pct_at_s": s100[0],
            "rss_peak_hwm_mib": max(s[2] for s in samples) / 2**20,
            "rss_growth_10_100_mib": growth / 2**20,
            "rss_allowance_mib": allowance_bytes / 2**20,
            "rss_strict_allowance_mib": strict_bytes / 2**20}


def residual_figures(t, residual, turnover, t_end):
    """Ledger figures over the run 0 <= t <= t_end (arrays of the samples in it)."""
    final = turnover[-1]
    first = t <= 0.1 * t_end
    last = t >= 0.9 * t_end
    ok = turnover > 0
    rel_t = np.abs(residual[ok]) / turnover[ok]
    slope = np.polyfit(t, residual, 1)[0] if len(t) >= 2 else 0.0
    i_first_end = np.nonzero(first)[0][-1]
    return {"turnover_final_j": float(final),
            "residual_final_j": float(residual[-1]),
            "first_tenth_max_abs_residual_j": float(np.max(np.abs(residual[first]))),
            "first_tenth_rel_final_turnover": float(np.max(np.abs(residual[first])) / final),
            "first_tenth_rel_its_turnover": float(np.max(np.abs(residual[first])) / turnover[i_first_end])
            if turnover[i_first_end] > 0 else None,
            "last_tenth_max_abs_residual_j": float(np.max(np.abs(residual[last]))),
            "last_tenth_rel_final_turnover": float(np.max(np.abs(residual[last])) / final),
            "max_abs_residual_rel_final_turnover": float(np.max(np.abs(residual)) / final),
            "max_rel_residual_over_run": float(np.max(rel_t)) if len(rel_t) else None,
            "trend_slope_j_per_s": float(slope),
            "trend_rel_final_turnover": float(slope * t_end / final),
            "ledger_points": int(len(t))}


def ledger_checks(part, fig):
    return [("%s ledger: max |residual(t)| / turnover(t)" % part, fig["max_rel_residual_over_run"], LIMIT_REL_RESIDUAL),
            ("%s ledger: last tenth max |residual| / final turnover" % part, fig["last_tenth_rel_final_turnover"],
             LIMIT_LEAK),
            ("%s ledger: |trend x run length| / final turnover" % part, abs(fig["trend_rel_final_turnover"]),
             LIMIT_LEAK)]


def wall_clearance(positions, radius, centre, half):
    """Per sphere and axis the distance its centre lies past the wall contact surface, in radii
    (> 0: overlapping a wall by that much), and whether every centre lies inside the cavity."""
    d = np.abs(positions - centre[None, :])
    past = (d - (half[None, :] - radius[:, None])) / radius[:, None]
    inside = bool(np.all(d <= half[None, :]))
    return float(np.max(past)), inside


def failure_of_run(part, rc, err):
    if rc == 0:
        return None
    lines = err.strip().splitlines()
    line = next((l for l in lines if l.startswith("pdamp: error")), lines[-1] if lines else "")
    if "left the cavity" in err:
        return "%s escape: a sphere left the cavity (exit %d): %s" % (part, rc, line)
    return "%s run failed (exit %d): %s" % (part, rc, line)


def part_shake(a, out):
    steps = a.steps if a.steps else (10**6 if a.quick else 10**8)
    base = [a.pdamp, "shake", SHAKE_CASE, "--json"]
    say("shake: probe for the step")
    probe = subprocess.run(base + ["--quiet", "--set", "shake/duration=1e-3", "--set", "shake/window=1e-3"],
                           cwd=ROOT, capture_output=True, text=True)
    if probe.returncode != 0:
        return {"failures": ["shake probe failed (exit %d): %s" % (probe.returncode, probe.stderr.strip())]}, []
    dt = json.loads(probe.stdout)["dt_s"]
    duration = steps * dt
    sample_interval = duration / SHAKE_SAMPLES
    with open(os.path.join(ROOT, SHAKE_CASE)) as f:
        settle_text = [l for l in f if l.strip().startswith("set settle")]
    settle = float(settle_text[0].split("=", 1)[1]) if settle_text else 0.05
    h5_path = os.path.join(out, "shake.h5")
    argv = base + ["--set", "shake/duration=%.17g" % duration,
                   "--set", "shake/sample_interval=%.17g" % sample_interval,
                   "--set", "shake/snapshot_interval=%.17g" % (settle + duration),
                   "-o", h5_path]
    say("shake: %d steps of %.3g s = %.6g s of shaking, samples every %.6g s" % (steps, dt, duration, sample_interval))
    rc, wall, summary, err, samples = run_pdamp(argv, "shake", out, a.rss_interval, "shake")
    fig = {"case": SHAKE_CASE, "command": " ".join(argv), "dt_s": dt, "shake_steps_asked": steps,
           "duration_s": duration, "sample_interval_s": sample_interval, "exit_code": rc, "wall_time_s": wall}
    failures, checks = [], []
    f_run = failure_of_run("shake", rc, err)
    if f_run:
        failures.append(f_run)
    if summary:
        fig["json"] = summary
        n_settle = int(round(settle / dt))
        fig["steps_reported"] = summary["steps"]
        fig["settle_steps"] = n_settle
        fig["shake_steps_run"] = summary["steps"] - n_settle
        if summary["steps"] - n_settle != steps:
            failures.append("shake steps: %d run, %d asked" % (summary["steps"] - n_settle, steps))
    if not os.path.exists(h5_path):
        failures.append("shake: no results file")
        return dict(fig, failures=failures, memory=memory_figures(samples, 0)), checks
    with h5py.File(h5_path, "r") as h5:
        s = {k: h5["series"][k][()] for k in h5["series"]}
        prm = parameters_of(h5)
        t = s["time"]
        dissipated = s["dissipated_normal"] + s["dissipated_friction_pp"] + s["dissipated_friction_pw"]
        turnover = np.abs(s["work_walls"]) + dissipated
        on = t >= 0
        t_end = t[-1]
        fig["samples"] = int(len(t))
        fig["series_end_s"] = float(t_end)
        ledger = residual_figures(t[on], s["energy_residual"][on], turnover[on], t_end)
        ledger["turnover_definition"] = "|series/work_walls| + dissipated_normal + dissipated_friction_pp + dissipated_friction_pw"
        ledger["kinetic_mean_last_tenth_j"] = float(np.mean(s["kinetic"][t >= 0.9 * t_end]))
        ledger["work_walls_final_j"] = float(s["work_walls"][-1])
        ledger["dissipated_final_j"] = float(dissipated[-1])
        fig["ledger"] = ledger
        checks += ledger_checks("shake", ledger)
        n_snap = 0
        if "snapshots" in h5:
            snap_t = h5["snapshots/time"][()]
            n_snap = len(snap_t)
            k = n_snap - 1
            pos = h5["snapshots/position_%d" % k][()]
            radius = h5["snapshots/radius"][()]
            cz = float(np.interp(snap_t[k], t, s["cavity_z"]))
            half = 0.5 * np.array([float(prm["cavity/length"]), float(prm["cavity/width"]), float(prm["cavity/height"])])
            past, inside = wall_clearance(pos, radius, np.array([0.0, 0.0, cz]), half)
            fig["escape"] = {"last_snapshot_time_s": float(snap_t[k]), "spheres": int(len(pos)),
                             "all_centres_inside": inside, "max_wall_overlap_radii": past}
            if not inside:
                failures.append("shake escape: a sphere centre outside the cavity in the last snapshot (t = %g s)"
                                % snap_t[k])
            checks.append(("shake escape: largest wall overlap in the last snapshot [radii]", past, LIMIT_WALL_OVERLAP))
        else:
            fig["escape"] = {"last_snapshot_time_s": None}
        n_particles = summary["n_particles"] if summary else 512
        strict = len(t) * (12 * 8 + 4) + n_snap * n_particles * 6 * 8
        allowance = 2 * strict + SLACK_BYTES
        fig["memory_allowance_detail"] = "2 x (%d samples x 100 B + %d snapshots x %d x 48 B) + 8 MiB" % (
            len(t), n_snap, n_particles)
    mem = memory_figures(samples, allowance, strict)
    fig["memory"] = mem
    if mem.get("rss_samples"):
        checks.append(("shake memory: RSS growth 10 -> 100 %% [MiB] (allowance %.2f MiB)" % mem["rss_allowance_mib"],
                       mem["rss_growth_10_100_mib"], mem["rss_allowance_mib"]))
    fig["failures"] = failures
    return fig, checks


def part_coupled(a, out):
    seconds = a.seconds if a.seconds else (1.0 if a.quick else 100.0)
    fractions = [0.01, 0.1, 1.0]
    runs = []
    failures, checks = [], []
    fig = {"case": COUPLED_CASE, "frequency_hz": COUPLED_FREQUENCY, "model": "lumped", "drive_seconds": seconds}
    for frac in fractions:
        T = seconds * frac
        full = frac == 1.0
        stem = "coupled" if full else "coupled_%gpct" % (frac * 100)
        h5_path = os.path.join(out, stem + ".h5")
        argv = [a.pdamp, "run", COUPLED_CASE, "--json", "--set", "structure/model=lumped",
                "--set", "drive/frequency=%g" % COUPLED_FREQUENCY,
                "--set", "time/min=%.17g" % T, "--set", "time/max=%.17g" % T, "-o", h5_path]
        if not full:
            argv += ["--snapshot-cycles", "0"]
        say("coupled: %g s of drive (%g %%)" % (T, frac * 100))
        rc, wall, summary, err, samples = run_pdamp(argv, stem, out, a.rss_interval, stem)
        runs.append({"fraction": frac, "drive_s": T, "stem": stem, "command": " ".join(argv), "exit_code": rc,
                     "wall_time_s": wall, "json": summary, "h5": h5_path, "samples": samples})
        f_run = failure_of_run("coupled (%g s)" % T, rc, err)
        if f_run:
            failures.append(f_run)
            break
    fig["runs"] = [{k: v for k, v in r.items() if k not in ("samples", "h5")} for r in runs]
    if failures or not all(r["json"] for r in runs):
        if not failures:
            failures.append("coupled: a run printed no JSON summary")
        fig["failures"] = failures
        fig["memory"] = memory_figures(runs[-1]["samples"], 0)
        return fig, checks
    full = runs[-1]
    fig["wall_time_s"] = full["wall_time_s"]
    fig["command"] = full["command"]
    t = np.array([0.0] + [r["json"]["simulated_time_s"] for r in runs])
    residual = np.array([0.0] + [r["json"]["energy_residual_j"] for r in runs])
    turnover = np.array([0.0] + [abs(r["json"]["drive_work_j"]) + r["json"]["dissipated_j"] for r in runs])
    ledger = residual_figures(t, residual, turnover, t[-1])
    ledger["turnover_definition"] = "|drive_work_j| + dissipated_j (structural + normal + both frictions)"
    ledger["times_s"] = t.tolist()
    ledger["residual_j"] = residual.tolist()
    ledger["turnover_j"] = turnover.tolist()
    ledger["rel_residual"] = [abs(r) / u if u > 0 else None for r, u in zip(residual, turnover)]
    ledger["coupling_mismatch_final_j"] = full["json"].get("coupling_mismatch_j")
    ledger["note"] = ("run -o writes no ledger series: the ledger at 1 %, 10 % and 100 % of the run from three runs "
                      "of the same trajectory (prefix check below); the program's own guard checks the particles' "
                      "ledger at every drive cycle")
    fig["ledger"] = ledger
    checks += ledger_checks("coupled", ledger)
    with h5py.File(full["h5"], "r") as h5:
        ts = h5["series/time"][()]
        zs = h5["series/tip_displacement"][()]
        prm = parameters_of(h5)
        prefix = []
        for r in runs[:-1]:
            with h5py.File(r["h5"], "r") as hp:
                zp = hp["series/tip_displacement"][()]
            n = min(len(zp), len(zs))
            prefix.append({"drive_s": r["drive_s"], "samples": int(len(zp)),
                           "identical": bool(np.array_equal(zp[:n], zs[:n])),
                           "max_abs_difference_m": float(np.max(np.abs(zp[:n] - zs[:n])))})
        fig["prefix_runs"] = prefix
        if not all(p["identical"] for p in prefix):
            failures.append("coupled: the short runs are not prefixes of the long one (tip series differ), "
                            "so their ledger figures are not the long run's")
        n_snap = 0
        if "snapshots" in h5 and len(h5["snapshots/time"]):
            snap_t = h5["snapshots/time"][()]
            n_snap = len(snap_t)
            k = n_snap - 1
            pos = h5["snapshots/position_%d" % k][()]
            radius = h5["snapshots/radius"][()]
            z_tip = float(np.interp(snap_t[k], ts, zs))
            centre = np.array([float(prm["beam/length"]) - float(prm["cavity/setback"]), 0.0,
                               0.5 * float(prm["beam/thickness"]) + float(prm["cavity/offset"]) + z_tip])
            half = 0.5 * np.array([float(prm["cavity/length"]), float(prm["cavity/width"]), float(prm["cavity/height"])])
            worst_past, all_inside = -np.inf, True
            for j in range(n_snap):  # every kept snapshot (the last cycles), the last one reported apart
                zj = float(np.interp(snap_t[j], ts, zs))
                cj = centre.copy()
                cj[2] += zj - z_tip
                past_j, inside_j = wall_clearance(h5["snapshots/position_%d" % j][()], radius, cj, half)
                worst_past = max(worst_past, past_j)
                all_inside = all_inside and inside_j
            past, inside = wall_clearance(pos, radius, centre, half)
            fig["escape"] = {"last_snapshot_time_s": float(snap_t[k]), "spheres": int(len(pos)),
                             "all_centres_inside": inside, "max_wall_overlap_radii": past,
                             "snapshots_checked": n_snap, "all_snapshots_inside": all_inside,
                             "max_wall_overlap_radii_all_snapshots": worst_past}
            if not (inside and all_inside):
                failures.append("coupled escape: a sphere centre outside the cavity in the last %d snapshots" % n_snap)
            checks.append(("coupled escape: largest wall overlap in the last %d snapshots [radii]" % n_snap,
                           worst_past, LIMIT_WALL_OVERLAP))
        else:
            fig["escape"] = {"last_snapshot_time_s": None}
        cycles = full["json"]["simulated_time_s"] * COUPLED_FREQUENCY
        strict = len(ts) * 4 * 8 + cycles * BYTES_PER_CYCLE
        allowance = 2 * strict + SLACK_BYTES
        fig["samples"] = int(len(ts))
        fig["memory_allowance_detail"] = "2 x (%d samples x 32 B + %d cycles x %d B) + 8 MiB" % (
            len(ts), cycles, BYTES_PER_CYCLE)
    mem = memory_figures(full["samples"], allowance, strict)
    fig["memory"] = mem
    if mem.get("rss_samples"):
        checks.append(("coupled memory: RSS growth 10 -> 100 %% [MiB] (allowance %.2f MiB)" % mem["rss_allowance_mib"],
                       mem["rss_growth_10_100_mib"], mem["rss_allowance_mib"]))
    fig["failures"] = failures
    return fig, checks


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pdamp", default=os.path.join(ROOT, "build", "apps", "pdamp"))
    ap.add_argument("--quick", action="store_true", help="1e6 steps of shaking and 1 s of coupled drive")
    ap.add_argument("--parts", default="shake,coupled", help="comma-separated: shake, coupled")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "soak"))
    ap.add_argument("--steps", type=int, default=0, help="shaking steps (default 1e8, --quick 1e6)")
    ap.add_argument("--seconds", type=float, default=0.0, help="coupled drive time [s] (default 100, --quick 1)")
    ap.add_argument("--rss-interval", type=float, default=0.0,
                    help="seconds between RSS samples (default 2, --quick 0.2)")
    a = ap.parse_args()
    parts = [p.strip() for p in a.parts.split(",") if p.strip()]
    known = {"shake": part_shake, "coupled": part_coupled}
    for p in parts:
        if p not in known:
            print("soak.py: --parts = %s: unknown part %s (known: shake, coupled)" % (a.parts, p), file=sys.stderr)
            sys.exit(2)
    if not a.rss_interval > 0:
        a.rss_interval = 0.2 if a.quick else 2.0
    a.pdamp = os.path.abspath(a.pdamp)
    a.out = os.path.abspath(a.out)
    if not os.access(a.pdamp, os.X_OK):
        print("soak.py: --pdamp %s: not an executable" % a.pdamp, file=sys.stderr)
        sys.exit(2)
    os.makedirs(a.out, exist_ok=True)
    version = subprocess.run([a.pdamp, "--version"], capture_output=True, text=True).stdout.strip()
    report = {"date": datetime.date.today().isoformat(), "host": platform.node(), "pdamp": a.pdamp,
              "pdamp_version": version, "quick": a.quick, "command": " ".join(sys.argv), "parts": {}}
    say("soak: %s (%s), out %s" % (a.pdamp, version.splitlines()[0] if version else "?", a.out))
    failures = []
    start = time.monotonic()
    for p in parts:
        t0 = time.monotonic()
        fig, checks = known[p](a, out=a.out)
        fig["part_wall_time_s"] = time.monotonic() - t0
        fig["checks"] = []
        for name, value, limit in checks:
            ok = value is not None and np.isfinite(value) and value <= limit
            fig["checks"].append({"check": name, "value": value, "limit": limit, "ok": bool(ok)})
            say("  %-4s %s = %s (limit %g)" % ("ok" if ok else "FAIL", name,
                                              "%.4g" % value if value is not None else "none", limit))
            if not ok:
                failures.append("%s = %s above %g" % (name, "%.4g" % value if value is not None else "none", limit))
        for f in fig.get("failures", []):
            say("  FAIL %s" % f)
        failures += fig.get("failures", [])
        report["parts"][p] = fig
        m = fig.get("memory", {})
        if m.get("rss_samples"):
            say("  %s memory: RSS %.2f / %.2f / %.2f MiB at 10 / 50 / 100 %%, growth %.3f MiB, allowance %.2f MiB "
                "(the growing data itself, samples x columns x 8 B: %.2f MiB)" % (
                    p, m["rss_10pct_mib"], m["rss_50pct_mib"], m["rss_100pct_mib"], m["rss_growth_10_100_mib"],
                    m["rss_allowance_mib"], m["rss_strict_allowance_mib"]))
        say("  %s: %.1f s of wall" % (p, fig["part_wall_time_s"]))
    report["wall_time_s"] = time.monotonic() - start
    report["failures"] = failures
    report["passed"] = not failures
    with open(os.path.join(a.out, "soak.json"), "w") as f:
        json.dump(report, f, indent=1, default=float)
    say("soak: %s in %.0f s; figures in %s" % ("passed" if not failures else "FAILED", report["wall_time_s"],
                                               os.path.join(a.out, "soak.json")))
    if failures:
        for f in failures:
            print("soak: FAIL: " + f, file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
