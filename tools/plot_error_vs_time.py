#!/usr/bin/python3
"""Error against time for `texfilter bench`: one panel per scene, one point per mode (RMSE
against the ground truth over its time, both on log axes), the Pareto frontier (no other mode is
both faster and more accurate) drawn as a step line, the scene's bound as a dotted line (a red
bar above each point where modes have bounds of their own), and the
band below the reference's own K vs 4K error (errors there are not resolved) shaded; hardware,
custom and CPU-peer modes told apart by marker and colour. Labels are placed where they overlap
no other label and no point (greedy, with a leader line when moved away). Points far above the
others (over 30 times the median error) are drawn at the top edge as arrows with their value, so
they do not squeeze the good modes against the axis.

Usage: /usr/bin/python3 tools/plot_error_vs_time.py report.json error_vs_time.png [labels.json]
labels.json, when given, receives every label's text and its box in pixels as saved (the tests check that
no two overlap).
Needs matplotlib (Debian: python3-matplotlib, installed by tools/deps.sh). Exit 3 without it.
"""
import json
import math
import sys
import textwrap

STYLE = {
    "hardware": dict(marker="s", color="#1f77b4", label="hardware sampler"),
    "custom": dict(marker="o", color="#ff7f0e", label="custom shader"),
    "cpu": dict(marker="^", color="#2ca02c", label="CPU peer (OpenImageIO)"),
}
DPI = 100
PANEL_W, PANEL_H = 6.6, 5.0   # inches per scene panel
MIN_WIDTH = 13.0              # inches: at least 1300 px wide at DPI
OUTLIER_FACTOR = 30.0         # errors this many times the median are drawn off-scale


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


def error_range(errors, bounds):
    """The y range: the errors within OUTLIER_FACTOR of the median, the bounds near them."""
    positive = sorted(e for e in errors if e > 0)
    if not positive:
        return 1e-4, 1.0
    median = positive[len(positive) // 2]
    kept = [e for e in positive if e <= OUTLIER_FACTOR * median]
    low, high = min(kept), max(kept)
    for b in bounds:
        if 0 < b <= OUTLIER_FACTOR * high:
            high = max(high, b)
            low = min(low, b)
    if high / low < 10:  # at least a decade, centred
        mid = math.sqrt(high * low)
        low, high = mid / math.sqrt(10), mid * math.sqrt(10)
    return low / 1.5, high * 1.5


def overlap(a, b):
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w * h if w > 0 and h > 0 else 0.0


def text_box(note, renderer):
    """The box of an annotation's text alone (its own extent includes the leader line)."""
    from matplotlib.text import Text

    note.update_positions(renderer)  # where the text goes is worked out at draw time
    return Text.get_window_extent(note, renderer)


def place_labels(ax, renderer, items, obstacles):
    """Greedy label placement: for each (x, y, text, color) in display order, the first offset
    around the point (nearest first) whose box overlaps no placed label, no point and stays inside
    the axes; the least overlapping one when none is free. Returns the labels."""
    from matplotlib.transforms import Bbox

    offsets = []
    for radius in (1, 2, 3, 4, 6, 8):
        for dx, dy in ((1, 0.6), (1, -1.4), (-1, 0.6), (-1, -1.4), (0, 1.4), (0, -2.4), (1.6, -0.4), (-1.6, -0.4)):
            offsets.append((dx * 7 * radius, dy * 7 * radius))
    placed, notes = [], []  # the boxes with a margin (for the placement), and the labels
    axes_box = ax.get_window_extent(renderer)
    for x, y, text, color in items:
        best = None
        for dx, dy in offsets:
            ha = "left" if dx > 0 else "right" if dx < 0 else "center"
            va = "bottom" if dy > 0 else "top"
            note = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=8, ha=ha, va=va,
                               color=color, zorder=5)
            box = text_box(note, renderer).expanded(1.05, 1.15)
            outside = not (axes_box.x0 <= box.x0 and box.x1 <= axes_box.x1 and
                           axes_box.y0 <= box.y0 and box.y1 <= axes_box.y1)
            cost = sum(overlap(box, p) for p in placed) + sum(overlap(box, o) for o in obstacles)
            cost += 1e6 if outside else 0
            if best is None or cost < best[0]:
                if best is not None:
                    best[1].remove()
                best = (cost, note, box, dx, dy)
            else:
                note.remove()
            if cost == 0:
                break
        _, note, box, dx, dy = best
        if math.hypot(dx, dy) > 12:
            note.remove()
            ha = "left" if dx > 0 else "right" if dx < 0 else "center"
            va = "bottom" if dy > 0 else "top"
            note = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=8, ha=ha, va=va,
                               color=color, zorder=5,
                               arrowprops=dict(arrowstyle="-", color="gray", linewidth=0.6, shrinkA=0, shrinkB=3))
            box = text_box(note, renderer).expanded(1.05, 1.15)
        placed.append(box)
        notes.append(note)
    return notes


def draw_scene(ax, scene, used):
    """Draws one panel; adds to `used` the legend entries it needs (bound, bars, band, off scale)."""
    points, items = [], []
    errors = [m["rmse"] for m in scene["modes"] if usable(m.get("rmse")) and usable(m.get("time_ms"))]
    bounds = sorted({m["max_rmse"] for m in scene["modes"] if usable(m.get("max_rmse"))})
    low, high = error_range(errors, bounds)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(low, high)
    floor = low * 1.05
    plotted, bound_marks = [], []
    for mode in scene["modes"]:
        t, e = mode.get("time_ms"), mode.get("rmse")
        if not (usable(t) and usable(e)) or t <= 0:
            continue
        style = STYLE.get(mode["family"], STYLE["custom"])
        failed = not mode.get("pass", True)
        label = mode["mode"] + (" (FAIL)" if failed else "")
        if e > high:  # off the scale: an arrow at the top edge with the value
            y = high / 1.12
            ax.scatter([t], [y], marker="^", color=style["color"], s=90, zorder=4, edgecolors="black", linewidths=0.8)
            label += f" {e:.3g}, off scale"
            used.add("off scale")
        else:
            y = max(e, floor)
            ax.scatter([t], [y], marker=style["marker"], color=style["color"], s=40, zorder=4,
                       edgecolors="black" if failed else "none", linewidths=1.4)
        plotted.append((t, y))
        items.append((t, y, label, "#b00000" if failed else "black"))
        points.append((t, e, mode["mode"]))
    frontier = pareto(points)
    if frontier:
        ax.step([p[0] for p in frontier], [min(p[1], high) for p in frontier], where="post", color="gray",
                linestyle="--", linewidth=1, zorder=2)
    if len(bounds) == 1 and all(m.get("max_rmse") == bounds[0] for m in scene["modes"]):
        # One bound for every mode: a line across the panel.
        if low < bounds[0] < high:
            ax.axhline(bounds[0], color="#b00000", linestyle=":", linewidth=1.2, zorder=1)
            used.add("bound")
            ax.text(0.995, bounds[0], f"bound {bounds[0]:.3g}", transform=ax.get_yaxis_transform(), ha="right",
                    va="bottom", fontsize=7, color="#b00000")
    else:
        # A bound per mode: a red bar above each point at its bound, joined to it by a dotted line.
        for mode in scene["modes"]:
            t, b, e = mode.get("time_ms"), mode.get("max_rmse"), mode.get("rmse")
            if usable(t) and t > 0 and usable(b) and low < b < high:
                ax.scatter([t], [b], marker="_", color="#b00000", s=120, linewidths=1.6, zorder=3)
                used.add("bars")
                if usable(e):
                    ax.plot([t, t], [max(min(e, high), floor), b], color="#b00000", linestyle=":", linewidth=0.7,
                            zorder=1)
                bound_marks.append((t, b))
    k = scene.get("reference", {}).get("k_vs_4k_rmse")
    if usable(k) and k > low:
        ax.axhspan(low, min(k, high), color="#999999", alpha=0.15, zorder=0, linewidth=0)
        used.add("band")
    if plotted:
        ts = [p[0] for p in plotted]
        ax.set_xlim(min(ts) / 2.2, max(ts) * 2.2)
    ax.set_xlabel("time per frame, ms (GPU timestamps; CPU peer: wall clock)", fontsize=8)
    ax.set_ylabel("RMSE vs ground truth (linear)", fontsize=8)
    # Plain numbers at 1, 2 and 5 of each decade: a range of a decade or two still has labels.
    from matplotlib.ticker import FuncFormatter, LogLocator

    plain = FuncFormatter(lambda v, _: f"{v:.0f}" if v >= 1000 else f"{v:.3g}")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(plain)
        axis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
        axis.set_minor_formatter(plain)
    ax.tick_params(labelsize=8)
    ax.tick_params(which="minor", labelsize=7)
    title = "\n".join(textwrap.wrap(scene["scene"], 48))
    ref = scene.get("reference", {})
    ax.set_title(f"{title}\n{scene['width']}x{scene['height']}, reference K vs 4K RMSE "
                 f"{ref.get('k_vs_4k_rmse', float('nan')):.2g}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    return items, plotted + bound_marks


def label_scene(ax, renderer, items, marks):
    from matplotlib.transforms import Bbox

    marker_boxes = []
    for t, y in marks:
        cx, cy = ax.transData.transform((t, y))
        marker_boxes.append(Bbox([[cx - 5, cy - 5], [cx + 5, cy + 5]]))
    return place_labels(ax, renderer, items, marker_boxes)


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        # Scene and mode names are text: "$...$" in one is not mathtext (a bad one failed the plot).
        matplotlib.rcParams["text.parse_math"] = False
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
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
    width = max(MIN_WIDTH, PANEL_W * cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width, PANEL_H * rows + 0.9), squeeze=False, dpi=DPI,
                             layout="constrained")
    device = report.get("run", {}).get("device") or report.get("device", "?")
    fig.suptitle(f"texfilter bench on {device}: error against time per scene", fontsize=12)
    families = sorted({m["family"] for s in scenes for m in s["modes"]})
    handles = [Line2D([], [], linestyle="none", marker=STYLE.get(f, STYLE["custom"])["marker"],
                      color=STYLE.get(f, STYLE["custom"])["color"], label=STYLE.get(f, STYLE["custom"])["label"])
               for f in families]
    for index in range(len(scenes), rows * cols):
        axes[index // cols][index % cols].axis("off")
    used = set()
    drawn = [draw_scene(axes[i // cols][i % cols], scene, used) for i, scene in enumerate(scenes)]
    optional = {
        "bound": Line2D([], [], color="#b00000", linestyle=":", label="the scene's bound (max RMSE), for all modes"),
        "bars": Line2D([], [], color="#b00000", linestyle="none", marker="_", markersize=10, markeredgewidth=1.6,
                       label="a mode's own bound"),
        "band": Patch(color="#999999", alpha=0.3, label="below the reference's K vs 4K error (not resolved)"),
        "off scale": Line2D([], [], linestyle="none", marker="^", color="white", markeredgecolor="black",
                            markersize=9, label=f"off scale (over {OUTLIER_FACTOR:.0f}x the median error)"),
    }
    handles += [Line2D([], [], color="gray", linestyle="--", label="Pareto frontier")]
    handles += [handle for key, handle in optional.items() if key in used]
    # The legend in a strip of its own at the bottom, outside the panels' layout.
    legend_h = 0.55 / (PANEL_H * rows + 0.9)
    fig.get_layout_engine().set(rect=(0, legend_h, 1, 1 - legend_h))
    fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0), ncol=min(len(handles), 4), fontsize=8,
               frameon=False)
    # Layout first (constrained layout settles the axes around titles and ticks), then the labels
    # against the final geometry.
    fig.canvas.draw()
    fig.set_layout_engine("none")
    renderer = fig.canvas.get_renderer()
    labels = []
    for index, scene in enumerate(scenes):
        labels.append((scene["scene"], label_scene(axes[index // cols][index % cols], renderer, *drawn[index])))
    fig.savefig(argv[2], dpi=DPI)
    if len(argv) == 4:
        # The boxes as the saved figure drew them (not as the placement predicted them).
        from matplotlib.text import Text

        layout = [{"scene": name, "labels": [{"text": n.get_text(), "box": list(Text.get_window_extent(n).bounds)}
                                             for n in notes]} for name, notes in labels]
        for scene in layout:
            for label in scene["labels"]:
                x, y, w, h = label["box"]
                label["box"] = [x, y, x + w, y + h]
        with open(argv[3], "w", encoding="utf-8") as f:
            json.dump({"width": fig.canvas.get_width_height()[0], "labels": layout}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
