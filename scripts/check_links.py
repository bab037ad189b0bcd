#!/usr/bin/env python3
"""Checks that every relative link of the Markdown docs resolves: the file exists and, for `FILE#anchor` or
`#anchor`, the target has a heading with that GitHub anchor. Links with a scheme (https:, mailto:) are not
followed. Exit status 1 with one line per broken link.

Usage: scripts/check_links.py [FILE.md...]   (default: README.md, CONTRIBUTING.md, docs/*.md, data_samples/README.md)
Needs only the Python standard library.
"""
import glob
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def strip_code(text):
    """Removes fenced blocks, indented code blocks and inline code, which hold no links."""
    out, fence = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fence = not fence
            out.append("")
            continue
        out.append("" if fence or line.startswith("    ") else re.sub(r"`[^`]*`", "", line))
    return "\n".join(out)


def anchors(path):
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to '-', repeats numbered."""
    seen, result, fence = {}, set(), False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.lstrip().startswith("```"):
                fence = not fence
            m = None if fence else re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
            if not m:
                continue
            slug = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            n = seen.get(slug, 0)
            seen[slug] = n + 1
            result.add(slug if n == 0 else f"{slug}-{n}")
    return result


def check(md):
    errors = []
    with open(md, encoding="utf-8") as f:
        text = strip_code(f.read())
    for target in LINK.findall(text):
        if re.match(r"[a-z][a-z0-9+.-]*:", target):
            continue
        file_part, _, anchor = target.partition("#")
        dest = os.path.normpath(os.path.join(os.path.dirname(md), file_part)) if file_part else md
        rel = os.path.relpath(md, ROOT)
        if not os.path.exists(dest):
            errors.append(f"{rel}: link to {target}: {os.path.relpath(dest, ROOT)} does not exist")
        elif anchor and (not dest.endswith(".md") or anchor not in anchors(dest)):
            errors.append(f"{rel}: link to {target}: no heading with anchor #{anchor}")
    return errors


def main():
    files = sys.argv[1:] or ([os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CONTRIBUTING.md"),
                              os.path.join(ROOT, "data_samples", "README.md")]
                             + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))))
    errors = [e for md in files for e in check(os.path.abspath(md))]
    for e in errors:
        print(e, file=sys.stderr)
    print(f"check_links: {len(files)} files, {len(errors)} broken links")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
