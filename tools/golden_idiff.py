#!/usr/bin/python3
"""Checks `texfilter check`'s verdicts with a tool nobody here wrote: OpenImageIO's idiff.

    golden_idiff.py REPORT.json ACTUAL_DIR

REPORT.json is what `texfilter check --json` wrote and ACTUAL_DIR the folder it wrote every image
to (`--write-actual`). For each image compared with its golden, idiff compares the golden with the
actual image using the mode's tolerance (a channel difference above max_channel_difference / 255,
i.e. idiff's -fail at half a step more, -failpercent 100 * max_fraction_beyond, and -hardfail at
half a step above hard_max_channel_difference); its count of pixels over the threshold must equal
ours, and its verdict our verdict on those two rules (idiff has no rule like fail_block, which
texfilter adds). Exit 0 when they all agree and every result passes, 1 otherwise.
"""
import json
import os
import re
import subprocess
import sys


def idiff(golden, actual, tolerance):
    fail = f"{(tolerance['max_channel_difference'] + 0.5) / 255.0:.6f}"
    percent = f"{100.0 * tolerance['max_fraction_beyond']:.6f}"
    hard = f"{(tolerance['hard_max_channel_difference'] + 0.5) / 255.0:.6f}"
    run = subprocess.run(["idiff", "-v", "-fail", fail, "-failpercent", percent, "-hardfail", hard, "-warn", fail,
                          "-warnpercent", percent, golden, actual], capture_output=True, text=True)
    over = [int(m.group(1)) for m in re.finditer(r"^\s*(\d+) pixels \([^)]*\) over " + re.escape(fail),
                                                  run.stdout, re.M)]
    return run.returncode, (over[-1] if over else 0), run.stdout


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    report, actual_dir = sys.argv[1], sys.argv[2]
    loaded = json.load(open(report))
    entries = loaded["results"] if isinstance(loaded, dict) else loaded  # format_version 1, or the old list
    agreed = disagreed = 0
    compared = [e for e in entries if e["verdict"] in ("pass", "warn", "fail")]
    for e in compared:
        actual = os.path.join(actual_dir, f"{e['scene']}-{e['mode']}.png")
        code, over, output = idiff(e["golden"], actual, e["tolerance"])
        idiff_pass = code == 0
        ours_pass = not (e["fails"]["fraction"] or e["fails"]["hard"])
        same = idiff_pass == ours_pass and over == e["beyond"] and code != 1
        verdict = "pass" if idiff_pass else ("warn" if code == 1 else "FAIL")
        print(f"{e['scene']:32} {e['mode']:22} texfilter {e['verdict']} ({e['beyond']} beyond), "
              f"idiff {verdict} ({over} over)  {'agree' if same else 'DISAGREE'}")
        if not same:
            print(output, file=sys.stderr)
        agreed += same
        disagreed += not same
    if not compared:
        print("golden_idiff: the report lists no image compared with a golden", file=sys.stderr)
        return 1
    print(f"{agreed} passed, {disagreed} failed")
    failed = [e for e in entries if not e["pass"]]
    return 0 if disagreed == 0 and not failed else 1


if __name__ == "__main__":
    sys.exit(main())
