"""What the parts of the speed-accuracy study share: running pdamp, writing tables."""
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def pdamp_json(pdamp, args):
    """Run `pdamp ARGS --json --quiet` and return its JSON summary (the first line of stdout)."""
    cmd = [pdamp] + args + ["--json", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    return json.loads(done.stdout.strip().splitlines()[0])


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


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(lines) + "\n"
