#!/usr/bin/python3
"""Error pictures for `texfilter bench`, from the linear EXRs it writes (the reference, the
coverage mask and every mode's image), one set per scene of report.json:

  SCENE-error.png   one panel per mode of its per-pixel error against the ground truth in linear
                    light (the RMS over R, G, B of mode - truth, so the mean of its square over the
                    covered pixels is the report's RMSE squared), a shared perceptually uniform
                    colour map (viridis) with a colour bar, each panel titled with its RMSE;
                    pixels no object covers are grey, NaN/Inf pixels magenta.
  SCENE-signed.png  the same panels of the signed error (mean over R, G, B of mode - truth) on a
                    diverging map (blue: darker than the truth, red: brighter), symmetric scale.
  SCENE-crops.png   a thumbnail of the truth with a box around the window (an eighth of the shorter
                    side, 12 to 64 pixels) where the modes differ most (the largest spread, over
                    the modes, of the mean error in the window),
                    then that window of the truth and of each mode, enlarged with nearest neighbour.
  SCENE-focus.png   with `bench --focus MODE` (report.json's "focus", the scene's
                    "focus_baseline"): MODE's error minus its baseline's per pixel on a diverging
                    map (blue: MODE closer to the truth, red: farther), with the share of covered
                    pixels where each is closer; the crops are then the window where MODE differs
                    most from the other modes (its mean error against theirs).
  SCENE-pictures.json  where each panel lies in those PNGs (pixels), the RMSE computed here,
                    the colour scale and the crop window, for the HTML report and the tests.

Usage: /usr/bin/python3 tools/plot_error_maps.py report.json EXR_DIR OUT_DIR
EXR_DIR holds SCENE-reference.exr, SCENE-coverage.exr and SCENE-MODE.exr (texfilter bench writes
them). Needs matplotlib, numpy and OpenImageIO's Python module (Debian: python3-matplotlib,
python3-numpy, python3-openimageio, installed by tools/deps.sh). Exit 3 without them, 2 on bad input.
"""
import json
import math
import os
import sys
import textwrap

DPI = 100
PANEL_TARGET = 360   # longest side of an error panel, pixels
CROP_TARGET = 256    # side of an enlarged crop panel, pixels
TITLE_H = 40         # title band above each panel
MARGIN = 14
HEADER_H = 46        # figure title
COLORBAR_W = 130     # colour bar and its labels
CROP_COLUMNS = 6
MISSING_COLOR = (0.85, 0.85, 0.85)   # uncovered pixels
NONFINITE_COLOR = (1.0, 0.0, 1.0)    # NaN/Inf pixels


def read_exr(oiio, np, path):
    image = oiio.ImageInput.open(path)
    if image is None:
        raise FileNotFoundError(f"{path}: {oiio.geterror()}")
    spec = image.spec()
    pixels = image.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    image.close()
    if pixels is None:
        raise ValueError(f"{path}: cannot read pixels")
    return np.asarray(pixels, dtype=np.float64).reshape(spec.height, spec.width, spec.nchannels)


def panel_scale(width, height, target):
    """Display scale: an integer enlargement for small images (nearest neighbour stays crisp), else
    a reduction to `target` pixels on the longest side."""
    longest = max(width, height)
    return float(max(1, target // longest)) if longest <= target else target / longest


def to_srgb(np, linear):
    c = np.clip(np.nan_to_num(linear, nan=0.0, posinf=1.0, neginf=0.0), 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)


def grid(count, max_columns):
    rows = max(1, math.ceil(count / max_columns))
    return min(count, math.ceil(count / rows)), rows


def add_panel(fig, fig_w, fig_h, x, y, w, h):
    ax = fig.add_axes([x / fig_w, 1 - (y + h) / fig_h, w / fig_w, h / fig_h])
    ax.set_axis_off()
    return ax


def error_figure(plt, np, scene, modes, errors, covered, finite, value_map, norm, cmap, colorbar_label, title):
    """One panel per mode of `errors[mode]` (2D) in a grid; returns the figure and the panels."""
    height, width = covered.shape
    scale = panel_scale(width, height, PANEL_TARGET)
    pw, ph = round(width * scale), round(height * scale)
    cols, rows = grid(len(modes), 4 if len(modes) != 9 else 3)
    fig_w = MARGIN + cols * (pw + MARGIN) + COLORBAR_W
    fig_h = HEADER_H + rows * (TITLE_H + ph + MARGIN)
    fig = plt.figure(figsize=(fig_w / DPI, fig_h / DPI), dpi=DPI)
    fig.text(MARGIN / fig_w, 1 - 14 / fig_h, title, fontsize=11, va="top", ha="left")
    panels = []
    image = None
    for index, mode in enumerate(modes):
        col, row = index % cols, index // cols
        x = MARGIN + col * (pw + MARGIN)
        y = HEADER_H + row * (TITLE_H + ph + MARGIN) + TITLE_H
        ax = add_panel(fig, fig_w, fig_h, x, y, pw, ph)
        values = np.ma.masked_array(value_map(errors[mode["mode"]]), mask=~covered)
        image = ax.imshow(values, cmap=cmap, norm=norm, interpolation="nearest", aspect="auto")
        bad = covered & ~finite[mode["mode"]]
        if bad.any():
            overlay = np.zeros((height, width, 4))
            overlay[bad] = (*NONFINITE_COLOR, 1.0)
            ax.imshow(overlay, interpolation="nearest", aspect="auto")
        rmse = mode["computed_rmse"]
        fig.text((x + pw / 2) / fig_w, 1 - (y - 4) / fig_h,
                 f"{mode['mode']} ({mode['family']})\nRMSE {rmse:.5f}" +
                 (f", {int(bad.sum())} NaN/Inf" if bad.any() else ""),
                 fontsize=9, ha="center", va="bottom")
        panels.append({"mode": mode["mode"], "x": x, "y": y, "w": pw, "h": ph, "rmse": rmse,
                       "pixels": int((covered & finite[mode["mode"]]).sum())})
    bar = fig.add_axes([(fig_w - COLORBAR_W + 10) / fig_w, MARGIN / fig_h,
                        18 / fig_w, (fig_h - HEADER_H - 2 * MARGIN) / fig_h])
    colorbar = fig.colorbar(image, cax=bar, extend="max" if norm.vmin == 0 else "both")
    colorbar.set_label(colorbar_label, fontsize=8)
    colorbar.ax.tick_params(labelsize=8)
    return fig, {"width": fig_w, "height": fig_h, "panel_scale": scale, "panels": panels}


def crop_window(np, errors, covered, size, focus=None):
    """Top-left corner of the size x size window with the largest spread over the modes of the
    mean error in it (integral images, every position); with `focus` (an index into `errors`), the
    window where that mode's mean error is farthest from the mean of the others'."""
    height, width = covered.shape
    means = []
    for error in errors:
        e = np.where(covered, np.nan_to_num(error, nan=0.0, posinf=0.0), 0.0)
        s = np.zeros((height + 1, width + 1))
        s[1:, 1:] = e.cumsum(0).cumsum(1)
        means.append(s[size:, size:] - s[:-size, size:] - s[size:, :-size] + s[:-size, :-size])
    stack = np.stack(means)
    if focus is not None and len(errors) > 1:
        others = np.delete(stack, focus, axis=0).mean(0)
        spread = np.abs(stack[focus] - others)
    else:
        spread = stack.max(0) - stack.min(0)
    y, x = np.unravel_index(int(np.argmax(spread)), spread.shape)
    return int(x), int(y)


def crops_figure(plt, np, scene, modes, images, reference, covered, errors, focus=None):
    from matplotlib.patches import Rectangle

    height, width = covered.shape
    size = max(4, min(min(width, height), max(12, min(64, min(width, height) // 8))))
    names = [m["mode"] for m in modes]
    x0, y0 = crop_window(np, [errors[m] for m in names], covered, size,
                         names.index(focus) if focus in names else None)
    k = max(1, CROP_TARGET // size)
    cw = size * k
    thumb_scale = panel_scale(width, height, cw)
    tw, th = round(width * thumb_scale), round(height * thumb_scale)
    cell_w, cell_h = max(cw, tw), max(cw, th)
    labels = ["whole truth", "truth"] + [m["mode"] for m in modes]
    cols, rows = grid(len(labels), CROP_COLUMNS)
    fig_w = MARGIN + cols * (cell_w + MARGIN)
    fig_h = HEADER_H + rows * (TITLE_H + cell_h + MARGIN)
    fig = plt.figure(figsize=(fig_w / DPI, fig_h / DPI), dpi=DPI)
    where = f"where {focus} differs most from the other modes" if focus in names else "where the modes differ most"
    title = (f"{scene['scene']}: the {size}x{size} window at ({x0}, {y0}) {where}, "
             f"enlarged {k}x (nearest neighbour); sRGB display of linear light")
    fig.text(MARGIN / fig_w, 1 - 8 / fig_h, "\n".join(textwrap.wrap(title, max(40, (fig_w - 2 * MARGIN) // 8))),
             fontsize=10, va="top")
    window = (slice(y0, y0 + size), slice(x0, x0 + size))
    panels = []
    for index, label in enumerate(labels):
        col, row = index % cols, index // cols
        x = MARGIN + col * (cell_w + MARGIN)
        y = HEADER_H + row * (TITLE_H + cell_h + MARGIN) + TITLE_H
        if index == 0:
            w, h = tw, th
            ax = add_panel(fig, fig_w, fig_h, x, y, w, h)
            ax.imshow(to_srgb(np, reference[..., :3]), interpolation="antialiased", aspect="auto",
                      extent=(0, width, height, 0))
            ax.add_patch(Rectangle((x0, y0), size, size, fill=False, edgecolor="red", linewidth=2))
            caption = f"truth, {width}x{height}"
        else:
            w, h = cw, cw
            ax = add_panel(fig, fig_w, fig_h, x, y, w, h)
            source = reference if index == 1 else images[label]
            ax.imshow(to_srgb(np, source[window][..., :3]), interpolation="nearest", aspect="auto")
            if index == 1:
                caption = "truth (reference)"
            else:
                e = errors[label][window]
                c = covered[window] & np.isfinite(e)
                local = math.sqrt(float((e[c] ** 2).mean())) if c.any() else 0.0
                caption = f"{label}\nRMSE here {local:.4f}"
        fig.text((x + w / 2) / fig_w, 1 - (y - 4) / fig_h, caption, fontsize=9, ha="center", va="bottom")
        panels.append({"label": label, "x": x, "y": y, "w": w, "h": h})
    return fig, {"width": fig_w, "height": fig_h, "window": [x0, y0, size, size], "scale": k, "panels": panels,
                 "focus": focus if focus in names else None}


def focus_figure(plt, np, colors, scene, focus, baseline, errors, covered, finite):
    """One panel: errors[focus] - errors[baseline] per pixel, diverging and symmetric; the shares
    of covered pixels where each mode is the closer to the truth."""
    height, width = covered.shape
    both = covered & finite[focus] & finite[baseline]
    d = np.where(both, np.nan_to_num(errors[focus]) - np.nan_to_num(errors[baseline]), np.nan)
    values = d[both]
    dmax = float(np.percentile(np.abs(values), 99.5)) if values.size else 0.0
    dmax = dmax if dmax > 0 else 1e-6
    pixels = max(1, int(both.sum()))
    closer = float((values < 0).sum()) / pixels
    farther = float((values > 0).sum()) / pixels
    scale = panel_scale(width, height, 2 * PANEL_TARGET)
    pw, ph = round(width * scale), round(height * scale)
    fig_w = MARGIN + pw + MARGIN + COLORBAR_W
    fig_h = HEADER_H + TITLE_H + ph + MARGIN
    fig = plt.figure(figsize=(fig_w / DPI, fig_h / DPI), dpi=DPI)
    fig.text(MARGIN / fig_w, 1 - 14 / fig_h, f"{scene['scene']}: {focus} against {baseline}, per pixel",
             fontsize=11, va="top", ha="left")
    x, y = MARGIN, HEADER_H + TITLE_H
    ax = add_panel(fig, fig_w, fig_h, x, y, pw, ph)
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad(MISSING_COLOR)
    image = ax.imshow(np.ma.masked_array(d, mask=~both), cmap=cmap, norm=colors.Normalize(-dmax, dmax),
                      interpolation="nearest", aspect="auto")
    fig.text((x + pw / 2) / fig_w, 1 - (y - 4) / fig_h,
             f"blue: {focus} closer to the truth ({100 * closer:.1f}% of the pixels), "
             f"red: {baseline} closer ({100 * farther:.1f}%)", fontsize=9, ha="center", va="bottom")
    bar = fig.add_axes([(fig_w - COLORBAR_W + 10) / fig_w, MARGIN / fig_h, 18 / fig_w,
                        (fig_h - HEADER_H - 2 * MARGIN) / fig_h])
    colorbar = fig.colorbar(image, cax=bar, extend="both")
    colorbar.set_label(f"error of {focus} - error of {baseline}\n(RMS over RGB, linear; +-{dmax:.3g}: the "
                       "99.5th percentile)", fontsize=8)
    colorbar.ax.tick_params(labelsize=8)
    return fig, {"width": fig_w, "height": fig_h, "mode": focus, "baseline": baseline, "vmax": dmax,
                 "closer_fraction": closer, "farther_fraction": farther,
                 "panel": {"x": x, "y": y, "w": pw, "h": ph}}


def save(fig, path):
    temp = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.{os.getpid()}.png")
    fig.savefig(temp, dpi=DPI)
    os.replace(temp, path)


def scene_pictures(plt, np, oiio, colors, scene, exr_dir, out_dir, focus=None):
    name = scene["scene"]
    reference = read_exr(oiio, np, os.path.join(exr_dir, f"{name}-reference.exr"))
    covered = read_exr(oiio, np, os.path.join(exr_dir, f"{name}-coverage.exr"))[..., 0] > 0.5
    modes, images, errors, signed, finite = [], {}, {}, {}, {}
    for mode in scene["modes"]:
        path = os.path.join(exr_dir, f"{name}-{mode['mode']}.exr")
        if not os.path.exists(path):
            continue
        image = read_exr(oiio, np, path)
        if image.shape[:2] != reference.shape[:2]:
            raise ValueError(f"{path}: {image.shape[1]}x{image.shape[0]}, the reference is "
                             f"{reference.shape[1]}x{reference.shape[0]}")
        d = image[..., :3] - reference[..., :3]
        ok = np.isfinite(image[..., :3]).all(axis=2)
        errors[mode["mode"]] = np.where(ok, np.sqrt((np.where(ok[..., None], d, 0) ** 2).mean(axis=2)), np.nan)
        signed[mode["mode"]] = np.where(ok, np.where(ok[..., None], d, 0).mean(axis=2), np.nan)
        finite[mode["mode"]] = ok
        c = covered & ok
        m = dict(mode)
        m["computed_rmse"] = math.sqrt(float((errors[mode["mode"]][c] ** 2).mean())) if c.any() else 0.0
        images[mode["mode"]] = image
        modes.append(m)
    if not modes:
        raise FileNotFoundError(f"{exr_dir}: no image of any mode of {name}")
    all_errors = np.concatenate([errors[m["mode"]][covered & finite[m["mode"]]] for m in modes])
    vmax = float(np.percentile(all_errors, 99.5)) if all_errors.size else 0.0
    vmax = vmax if vmax > 0 else max(float(all_errors.max()) if all_errors.size else 0.0, 1e-6)
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad(MISSING_COLOR)
    fig, error_layout = error_figure(
        plt, np, scene, modes, errors, covered, finite, lambda e: e, colors.Normalize(0, vmax), cmap,
        f"|mode - truth|, linear light (RMS over RGB)\nscale 0 to {vmax:.3g}: the 99.5th percentile "
        "of all panels; brighter is clipped",
        f"{name}: per-pixel error of each mode against the ground truth (shared scale)")
    error_file = f"{name}-error.png"
    save(fig, os.path.join(out_dir, error_file))
    plt.close(fig)

    all_signed = np.concatenate([np.abs(signed[m["mode"]][covered & finite[m["mode"]]]) for m in modes])
    smax = float(np.percentile(all_signed, 99.5)) if all_signed.size else 0.0
    smax = smax if smax > 0 else 1e-6
    diverging = plt.get_cmap("RdBu_r").copy()
    diverging.set_bad(MISSING_COLOR)
    fig, signed_layout = error_figure(
        plt, np, scene, modes, signed, covered, finite, lambda e: e, colors.Normalize(-smax, smax), diverging,
        f"mode - truth, mean over RGB\nscale +-{smax:.3g} (99.5th percentile of |value|); "
        "red: brighter than the truth", f"{name}: signed error (blue darker, red brighter than the truth)")
    signed_file = f"{name}-signed.png"
    save(fig, os.path.join(out_dir, signed_file))
    plt.close(fig)

    fig, crop_layout = crops_figure(plt, np, scene, modes, images, reference, covered, errors, focus)
    crops_file = f"{name}-crops.png"
    save(fig, os.path.join(out_dir, crops_file))
    plt.close(fig)
    layout = {"scene": name, "image_width": int(covered.shape[1]), "image_height": int(covered.shape[0]),
              "error_map": dict(file=error_file, vmax=vmax, **error_layout),
              "signed_map": dict(file=signed_file, vmax=smax, **signed_layout),
              "crops": dict(file=crops_file, **crop_layout), "focus": None}
    baseline = scene.get("focus_baseline")
    if focus in errors and baseline in errors:
        fig, focus_layout = focus_figure(plt, np, colors, scene, focus, baseline, errors, covered, finite)
        focus_file = f"{name}-focus.png"
        save(fig, os.path.join(out_dir, focus_file))
        plt.close(fig)
        layout["focus"] = dict(file=focus_file, **focus_layout)
    return layout


def main(argv):
    if len(argv) != 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        # Scene and mode names are text: "$...$" in one is not mathtext (a bad one failed the plot).
        matplotlib.rcParams["text.parse_math"] = False
        import matplotlib.colors as colors
        import matplotlib.pyplot as plt
        import numpy as np
        import OpenImageIO as oiio
    except ImportError as e:
        print(f"a module is missing ({e}); apt-get install python3-matplotlib python3-numpy python3-openimageio",
              file=sys.stderr)
        return 3
    try:
        with open(argv[1], encoding="utf-8") as f:
            report = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{argv[1]}: {e}", file=sys.stderr)
        return 2
    os.makedirs(argv[3], exist_ok=True)
    for scene in report.get("scenes", []):
        try:
            focus = (report.get("focus") or {}).get("mode")
            layout = scene_pictures(plt, np, oiio, colors, scene, argv[2], argv[3], focus)
        except (OSError, ValueError) as e:
            print(f"{scene.get('scene', '?')}: {e}", file=sys.stderr)
            return 2
        path = os.path.join(argv[3], f"{scene['scene']}-pictures.json")
        temp = f"{path}.{os.getpid()}.tmp"
        with open(temp, "w", encoding="utf-8") as f:
            json.dump(layout, f, indent=2)
            f.write("\n")
        os.replace(temp, path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
