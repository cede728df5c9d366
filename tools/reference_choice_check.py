#!/usr/bin/env python3
"""Checks the ground truth's per-pixel choice between the rows and the area samples
(rowsConvergeFaster in shaders/include/reference_types.h) on random scenes it has not seen: for
each case it draws a texture (checkerboard, noise or grid, at a random feature size), a
minification along u and v (2 to 128 texels per pixel along u, v from 1/16 to 2 times that), a
rotation of the texture in the quad's plane and a tilt of the quad, writes the scene (a 96x72
image, K = 1024, 64 strata per axis at most), and runs the reference twice: with the choice
(the default) and by area samples only (--reference-area-only). Both are unbiased; the ratio of
their K vs 4K RMSE says whether the choice made the estimate noisier (above 1) or less noisy
(below 1) than the area samples alone. Prints a Markdown table and a summary line: the cases the
rows took pixels in, those more than 5% noisier, those more than 5% less noisy. The same seed
gives the same scenes. Exit status 0, or 1 with --max-ratio R when a case's ratio exceeds R.

  tools/reference_choice_check.py [--texfilter build/texfilter] [--seed 1] [--cases 24]
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile


def random_case(rng, width, height, size):
    kind = rng.choice(["checkerboard", "noise", "grid"])
    if kind == "checkerboard":
        texture = {"pattern": kind, "size": [size, size], "cells": rng.choice([8, 32, 128]),
                   "color_a": [0.95, 0.95, 0.95], "color_b": [0.6, 0.05, 0.05]}
    elif kind == "noise":
        texture = {"pattern": kind, "size": [size, size], "cells": rng.choice([16, 64, 256]), "octaves": 4,
                   "color_a": [0.95, 0.8, 0.1], "color_b": [0.05, 0.1, 0.6]}
    else:
        texture = {"pattern": kind, "size": [size, size], "cells": rng.choice([8, 32]), "line_width": 0.1,
                   "color_a": [1, 1, 1], "color_b": [0.05, 0.2, 0.05]}
    su = 2 ** rng.uniform(1, 7)
    sv = su * 2 ** rng.uniform(-4, 1)
    rotate, tilt = rng.uniform(0, 90), rng.uniform(-60, 10)
    scene = {
        "description": "reference_choice_check.py: %s, %.1f x %.1f texels per pixel" % (kind, su, sv),
        "image": {"width": width, "height": height},
        "camera": {"position": [0, 0, 1.5], "target": [0, 0, 0], "fov_y": 60, "near": 0.05, "far": 10},
        "textures": {"t": texture},
        # The quad (1.8 x 1.4 at 1.5 units, 60 degrees) spans about the image.
        "objects": [{"shape": "quad", "texture": "t",
                     "transform": {"rotate": [tilt, 8, rotate], "scale": [1.8, 1.4, 1]},
                     "uv_scale": [su * width / size, sv * width / size]}],
        "bench": {"reference_samples": 1024, "reference_max_axis": 64},
        "filters": ["trilinear"],
    }
    return scene, (kind, su, sv, rotate, tilt)


def reference(texfilter, path, out, flags):
    cmd = [texfilter, "bench", path, "--runs", "1", "--no-peer", "-o", out] + flags
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "report.json")) as f:
        ref = json.load(f)["scenes"][0]["reference"]
    return ref["k_vs_4k_rmse"], ref.get("row_pixels_planned", 0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--texfilter", default="build/texfilter")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=24)
    ap.add_argument("--max-ratio", type=float, default=0.0, help="exit 1 when a case's ratio exceeds it")
    ap.add_argument("--shader-dir", default="", help="passed on to texfilter bench")
    args = ap.parse_args()
    extra = ["--shader-dir", args.shader_dir] if args.shader_dir else []
    rng = random.Random(args.seed)
    print("| case | texture | texels per pixel u x v | rotation | tilt | pixels planned for rows "
          "| K vs 4K area only | K vs 4K with the choice | ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    took = worse = better = 0
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scene.json")
        for i in range(args.cases):
            scene, (kind, su, sv, rotate, tilt) = random_case(rng, 96, 72, 1024)
            with open(path, "w") as f:
                json.dump(scene, f)
            area, _ = reference(args.texfilter, path, os.path.join(tmp, "a"), extra + ["--reference-area-only"])
            # A scene whose row pixels are a few (1% or less) and cheap would give them the area
            # samples (the rows' fixed costs): the rows at any scale, to check the choice itself.
            chosen, planned = reference(args.texfilter, path, os.path.join(tmp, "c"),
                                        extra + ["--reference-rows-at-any-scale"])
            ratio = chosen / area if area > 0 else 1.0
            took += planned > 0
            worse += ratio > 1.05
            better += ratio < 0.95
            worst = max(worst, ratio)
            print("| %d | %s | %.1f x %.1f | %.0f | %.0f | %d | %.3g | %.3g | %.2f |" %
                  (i, kind, su, sv, rotate, tilt, planned, area, chosen, ratio), flush=True)
    print("\nseed %d: %d cases, rows in %d, more than 5%% noisier in %d, more than 5%% less noisy in %d, "
          "worst ratio %.2f" % (args.seed, args.cases, took, worse, better, worst))
    return 1 if args.max_ratio > 0 and worst > args.max_ratio else 0


if __name__ == "__main__":
    sys.exit(main())
