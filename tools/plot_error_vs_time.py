#!/usr/bin/python3
"""Error against time for `texfilter bench`: one panel per scene, one point per mode (RMSE
against the ground truth over its time on a log axis), the Pareto frontier (no other mode is both
faster and more accurate) drawn as a step line; hardware, custom and CPU-peer modes told apart by
marker and colour.

Usage: /usr/bin/python3 tools/plot_error_vs_time.py report.json error_vs_time.png
Needs matplotlib (Debian: python3-matplotlib, installed by tools/deps.sh). Exit 3 without it.
"""
import json
import math
import sys

STYLE = {
    "hardware": dict(marker="s", color="#1f77b4", label="hardware sampler"),
    "custom": dict(marker="o", color="#ff7f0e", label="custom shader"),
    "cpu": dict(marker="^", color="#2ca02c", label="CPU peer (OpenImageIO)"),
}


def pareto(points):
    """Points (time, rmse, name) that no faster point beats, in time order."""
    frontier = []
    best = math.inf
    for t, e, name in sorted(points):
        if e < best:
            frontier.append((t, e, name))
            best = e
    return frontier


def usable(value):
    return isinstance(value, (int, float)) and math.isfinite(value)


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"matplotlib is not installed ({e}); apt-get install python3-matplotlib", file=sys.stderr)
        return 3
    with open(argv[1], encoding="utf-8") as f:
        report = json.load(f)
    scenes = report.get("scenes", [])
    if not scenes:
        print("no scenes in the report", file=sys.stderr)
        return 2
    cols = min(3, len(scenes))
    rows = (len(scenes) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 4.6 * rows), squeeze=False)
    for index, scene in enumerate(scenes):
        ax = axes[index // cols][index % cols]
        points = []
        seen = set()
        for mode in scene["modes"]:
            t, e = mode.get("time_ms"), mode.get("rmse")
            if not (usable(t) and usable(e)) or t <= 0:
                continue
            style = STYLE.get(mode["family"], STYLE["custom"])
            label = style["label"] if mode["family"] not in seen else None
            seen.add(mode["family"])
            ax.scatter([t], [e], marker=style["marker"], color=style["color"], s=36, zorder=3, label=label,
                       edgecolors="black" if not mode.get("pass", True) else "none", linewidths=1.2)
            ax.annotate(mode["mode"], (t, e), textcoords="offset points", xytext=(4, 3), fontsize=7)
            points.append((t, e, mode["mode"]))
        frontier = pareto(points)
        if frontier:
            ts = [p[0] for p in frontier]
            es = [p[1] for p in frontier]
            ax.step(ts, es, where="post", color="gray", linestyle="--", linewidth=1, zorder=2,
                    label="Pareto frontier")
        ax.set_xscale("log")
        ax.set_xlabel("time per frame, ms (log; GPU timestamps, CPU peer: wall clock)")
        ax.set_ylabel("RMSE vs ground truth (linear)")
        ref = scene.get("reference", {})
        ax.set_title(f"{scene['scene']} ({scene['width']}x{scene['height']}, "
                     f"K vs 4K RMSE {ref.get('k_vs_4k_rmse', float('nan')):.2g})", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    for index in range(len(scenes), rows * cols):
        axes[index // cols][index % cols].axis("off")
    fig.suptitle(f"texfilter bench on {report.get('device', '?')}", fontsize=11)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
