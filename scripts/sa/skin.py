"""Chart (d): the neighbour skin against cost (the same contacts, so the same physics).

The peers' scenes (hertz-mindlin, their start files) at `particles/skin` from 0.5 % to 20 % of
the diameter: the 5 g gas (64, 512) and the resting bed (512, amplitude 1e-9 after 0.1 s of
settling, as `pdamp bench --scene dense`). Runs one at a time (timing), fastest of two. The skin
changes which pairs are candidates and when the lists are rebuilt, never which touch: each
run's dissipated power is compared with the default skin's (0.025), and the table says whether
it is equal to all digits. Not every digit must agree: the pair rows are scanned in gap bins of
the skin, so forces may be summed in another order (round-off, then chaos in the gas).
"""
import os

from . import common

PEERS = os.path.join(common.ROOT, "apps", "cases", "peers")
DEFAULT_SKIN = 0.025
SCENES = {
    "gas": {"time/settle": 0.02, "shake/duration": 0.05, "shake/window": 0.05},
    "dense": {"time/settle": 0.1, "shake/amplitude": 1e-9, "shake/duration": 0.02, "shake/window": 0.02},
}


def plan(quick):
    if quick:
        return [("gas", 64, [0.01, 0.025, 0.1]), ("dense", 512, [0.01, 0.025, 0.1])]
    skins = [0.005, 0.01, 0.025, 0.05, 0.1, 0.2]
    return [("gas", 64, skins), ("gas", 512, skins), ("dense", 512, skins)]


def run(pdamp, quick):
    rows = []
    for scene, fill, skins in plan(quick):
        for skin in sorted(set(skins + [DEFAULT_SKIN])):
            best = None
            for _ in range(2):
                # The start file by full path: the case names it relative to the repository root.
                r = common.pdamp_json(pdamp, ["shake", os.path.join(PEERS, "shake_fill%d.prm" % fill)] + common.sets(
                    dict(SCENES[scene], **{"particles/skin": skin,
                                           "particles/start_file": os.path.join(PEERS, "data.fill%d" % fill)})))
                if best is None or r["us_per_step"] < best["us_per_step"]:
                    best = r
            rows.append({"scene": scene, "fill": fill, "skin": skin, "us_per_step": best["us_per_step"],
                         "rebuilds": best["neighbour_rebuilds"], "steps": best["steps"], "power_w": best["power_w"]})
    return rows


def curves(rows):
    out = {}
    for r in rows:
        out.setdefault((r["scene"], r["fill"]), []).append(r)
    return out


def plot(rows, out_dir, plt):
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    for k, ((scene, fill), rs) in enumerate(curves(rows).items()):
        rs = sorted(rs, key=lambda r: r["skin"])
        default = [r for r in rs if r["skin"] == DEFAULT_SKIN][0]
        a.semilogx([r["skin"] for r in rs], [r["us_per_step"] / default["us_per_step"] for r in rs], "o-",
                   color="C%d" % k, label="%s %d (%.3g us/step at %.3g)" % (scene, fill, default["us_per_step"],
                                                                          DEFAULT_SKIN))
        b.loglog([r["skin"] for r in rs], [max(r["rebuilds"], 0.5) / r["steps"] * 1000 for r in rs], "o-",
                 color="C%d" % k, label="%s %d" % (scene, fill))
    for ax in (a, b):
        ax.axvline(DEFAULT_SKIN, color="k", lw=0.6, ls=":")
        ax.set_xlabel("particles/skin (fraction of the diameter)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    a.set_ylabel("us per step / that at the default skin")
    b.set_ylabel("neighbour rebuilds per 1000 steps")
    fig.suptitle("Neighbour skin against cost (dotted: the default 0.025); the contacts are the same at every skin")
    common.save_figure(fig, out_dir, "skin.png", plt)


def table(rows):
    out = []
    for (scene, fill), rs in curves(rows).items():
        default = [r for r in rs if r["skin"] == DEFAULT_SKIN][0]
        for r in sorted(rs, key=lambda r: r["skin"]):
            same = r["power_w"] == default["power_w"]
            out.append([scene, fill, r["skin"], "%.4g" % r["us_per_step"], r["rebuilds"], "%.6g" % r["power_w"],
                        "equal" if same else "%+.2g W" % (r["power_w"] - default["power_w"])])
    # The resting bed dissipates almost nothing (A = 1e-9 m): there a difference is round-off of
    # a near-zero power, which the absolute column shows.
    return common.markdown_table(["scene", "fill", "skin", "us/step", "rebuilds", "power [W]",
                                  "vs default skin"], out)
