"""What the parts of the speed-accuracy study share: running pdamp, writing tables."""
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def json_line(stdout):
    """The JSON summary pdamp --json prints (the first line of stdout)."""
    return json.loads(stdout.strip().splitlines()[0])


def pdamp_json(pdamp, args):
    """Run `pdamp ARGS --json --quiet` and return its JSON summary."""
    cmd = [pdamp] + args + ["--json", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    return json_line(done.stdout)


def sets(pairs):
    """--set arguments from a dict of section/key -> value."""
    out = []
    for k, v in pairs.items():
        out += ["--set", "%s=%s" % (k, v)]
    return out


def write_json(path, data):
    with open(path, "w") as f:
        json.dump(data, f, sort_keys=True, separators=(",", ":"))
        f.write("\n")


def save_figure(fig, out_dir, name, plt):
    """Lay out, write out_dir/name at the charts' resolution and free the figure."""
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(lines) + "\n"


def moved_start_file(start, k, directory):
    """A copy of the LAMMPS-style start file `start` (scripts/make_start_files.py) with sphere 1
    moved by k x 1e-13 m along x, coordinates at full precision: one member of an ensemble of
    perturbed starts (a chaotic fill forgets a 1e-13 m change within a fraction of a second)."""
    out_lines = []
    with open(start) as f:
        lines = f.read().splitlines()
    in_atoms = False
    for line in lines:
        fields = line.split()
        if line.strip() == "Atoms":
            in_atoms = True
        elif in_atoms and len(fields) == 7:
            x, y, z = (float(v) for v in fields[4:7])
            if fields[0] == "1":
                x += k * 1e-13
            line = " ".join(fields[:4] + [f"{x:.17g}", f"{y:.17g}", f"{z:.17g}"])
        out_lines.append(line)
    path = os.path.join(directory, "%s.%d" % (os.path.basename(start), k))
    with open(path, "w") as f:
        f.write("\n".join(out_lines) + "\n")
    return path


def mean_stderr(values):
    """Mean and its standard error (n - 1 in the variance)."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, (var / n) ** 0.5



# The answer-error model's sensitivities (coupling/answer_error.h) are bounded from the steps
# whose per-impact envelope at the typical impact is at least this: finer, a difference is the
# ensembles' chaos and its ratio to a vanishing envelope says nothing of the step.
SENSITIVITY_FLOOR = 0.03


def sensitivity_bound(points):
    """The least sensitivity S for which S x envelope covers every step's measured change with
    two standard errors: the largest (|difference| + 2 s.e.) / envelope over (difference, s.e.,
    envelope) points whose envelope is at least SENSITIVITY_FLOOR. Shape-agnostic: it does not
    assume the answer converges as the envelope does, only bounds it where the step dominates.
    None without such a point."""
    usable = [(abs(d) + 2.0 * se) / e for d, se, e in points if e >= SENSITIVITY_FLOOR]
    return max(usable) if usable else None
