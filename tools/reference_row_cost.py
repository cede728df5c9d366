#!/usr/bin/env python3
"""Measures what one row of the ground truth's row estimator costs against one area sample on this
Vulkan device (shaders/include/reference_pixel.glsl). The constants REFERENCE_ROW_COST_* in
shaders/include/reference_types.h come from this tool's first version on lavapipe (the whole
reference time, the rows at the budget, no fixed part subtracted); docs/notebook/2026-12-ground-truth-rows.md ("What a
row costs") has that table and this version's, which agree on the shape. For each minification s
(texels per pixel along x) it writes a scene, a noise texture of 4096x4096 on a slightly tilted quad that
fills a 128x96 image, and runs the reference twice: by area samples only (--reference-area-only) and
by the rows wherever they apply (--reference-rows-always). A run's time per unit is its reference
seconds, less the fixed part, over its samples (a row counts as one); their ratio is a row's cost
in area samples. The fixed part (the shader's compile, the draws' readback) is a third run's time
with one area sample per pixel, and the rows' run also drops its row-prefix table's build
(report.json: table_seconds). Prints a Markdown table (median over --repeats, the runs
alternating).

  tools/reference_row_cost.py [--texfilter build/texfilter] [--sizes 8,32,...] [--repeats 2]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def scene(s):
    # The quad (1.8 x 1.4 at 1.5 units, 60 degrees) spans about the image; 4096 texels per copy.
    u = s * 128.0 / 4096.0
    return {
        "description": "reference_row_cost.py: %g texels per pixel" % s,
        "image": {"width": 128, "height": 96},
        "camera": {"position": [0, 0, 1.5], "target": [0, 0, 0], "fov_y": 60, "near": 0.05, "far": 10},
        "textures": {"noise": {"pattern": "noise", "size": [4096, 4096], "cells": 256, "octaves": 6,
                               "color_a": [0.95, 0.8, 0.1], "color_b": [0.05, 0.1, 0.6]}},
        "objects": [{"shape": "quad", "texture": "noise",
                     "transform": {"rotate": [-10, 8, 0], "scale": [1.8, 1.4, 1]}, "uv_scale": [u, u * 0.78]}],
        "bench": {"reference_samples": 1024, "reference_max_axis": 64},
        "filters": ["trilinear"],
    }


def run(texfilter, path, out, flags):
    cmd = [texfilter, "bench", path, "--runs", "1", "--no-peer", "-o", out] + flags
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "report.json")) as f:
        ref = json.load(f)["scenes"][0]["reference"]
    return ref["seconds"] - ref.get("table_seconds", 0.0), ref["total_samples_4k"], ref["k_vs_4k_rmse"]


# One area sample per pixel and pass: the reference's fixed time.
FIXED = ["--reference-area-only", "--reference-samples", "1", "--reference-density", "0.0625",
         "--reference-max-axis", "1"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--texfilter", default="build/texfilter")
    ap.add_argument("--sizes", default="8,32,64,128,256,512,2048", help="texels per pixel along x")
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    sizes = [float(x) for x in args.sizes.split(",")]
    print("| texels per pixel | pre-image texels | ns per area sample | ns per row | row cost (area samples) "
          "| K vs 4K area / rows |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for s in sizes:
            path = os.path.join(tmp, "scene.json")
            with open(path, "w") as f:
                json.dump(scene(s), f)
            area, rows = [], []
            for _ in range(args.repeats):
                fixed, _, _ = run(args.texfilter, path, os.path.join(tmp, "f"), FIXED)
                t, n, k_area = run(args.texfilter, path, os.path.join(tmp, "a"), ["--reference-area-only"])
                area.append((t - fixed) / n)
                t, n, k_rows = run(args.texfilter, path, os.path.join(tmp, "r"), ["--reference-rows-always"])
                rows.append((t - fixed) / n)
            a = statistics.median(area)
            r = statistics.median(rows)
            print("| %g | %.0f | %.1f | %.1f | %.1f | %.3g / %.3g |" %
                  (s, s * s, a * 1e9, r * 1e9, r / a, k_area, k_rows), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
