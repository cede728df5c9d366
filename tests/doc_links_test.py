#!/usr/bin/env python3
"""Every relative link in the project's Markdown files reaches a file that exists and, where it
names a section (#anchor), a heading of that file, by GitHub's anchor rule (lower case, spaces to
hyphens, punctuation other than hyphens and underscores dropped). Usage: doc_links_test.py ROOT"""
import pathlib
import re
import sys

LINK = re.compile(r"\]\(([^)\s#]*)(#[^)\s]*)?\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")


def anchors(path):
    found, in_code = set(), False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_code = not in_code
        match = None if in_code else HEADING.match(line)
        if match:
            found.add(re.sub(r"[^\w\- ]", "", match.group(1).lower()).replace(" ", "-"))
    return found


def main(root):
    root = pathlib.Path(root).resolve()
    skip = ("build", ".git", "tests/golden")
    bad = []
    for md in sorted(root.rglob("*.md")):
        rel = md.relative_to(root).as_posix()
        if any(rel == s or rel.startswith(s + "/") or rel.startswith(s + "-") for s in skip):
            continue
        text = md.read_text(encoding="utf-8")
        for number, line in enumerate(text.splitlines(), 1):
            for target, anchor in LINK.findall(line):
                if re.match(r"[a-z]+:", target):
                    continue  # http:, https:, mailto:
                path = (md.parent / target).resolve() if target else md
                if not path.exists():
                    bad.append(f"{rel}:{number}: {target}: no such file")
                elif anchor and path.suffix == ".md" and anchor[1:] not in anchors(path):
                    bad.append(f"{rel}:{number}: {target}{anchor}: no such section")
    for line in bad:
        print(line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
