#!/usr/bin/python3
"""Checks the user documentation (README.md and docs/), as the test docs_check:

  - README.md has at most 200 lines;
  - no date, issue number or "part N" appears in README.md or docs/ outside docs/results/
    (the reference pages say what is, the dated results what was measured when);
  - every relative link and image path in README.md and docs/ resolves, and every image they
    show is under 300 KB.

  tools/docs/check-docs.py [ROOT]     (default: the checkout this script is in)

One line per problem, "FILE:LINE: ..."; exit status 1 when there is any."""
import os
import re
import sys

MAX_README_LINES = 200
MAX_IMAGE_BYTES = 300_000
HISTORY = [
    (re.compile(r"\b(19|20)\d\d-(0[1-9]|1[0-2])(-\d\d)?\b"), "a date"),
    (re.compile(r"(?i)\bissues?\s*#?\d+"), "an issue number"),
    (re.compile(r"(?<![\w/&#])#\d+\b"), "an issue number"),
    (re.compile(r"(?i)\bpart\s+\d+\b"), "a 'part N'"),
]
LINK = re.compile(r"(!?)\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_IMG = re.compile(r"<img\s[^>]*src=\"([^\"]+)\"", re.I)


def markdown_files(root):
    files = [os.path.join(root, "README.md")]
    for dirpath, _, names in os.walk(os.path.join(root, "docs")):
        files += [os.path.join(dirpath, n) for n in sorted(names) if n.endswith(".md")]
    return [f for f in files if os.path.isfile(f)]


def check(root):
    problems = []
    readme = os.path.join(root, "README.md")
    with open(readme, encoding="utf-8") as f:
        n = sum(1 for _ in f)
    if n > MAX_README_LINES:
        problems.append(f"README.md:{n}: {n} lines (at most {MAX_README_LINES}: move reference to docs/)")
    results = os.path.join(root, "docs", "results") + os.sep
    for path in markdown_files(root):
        rel = os.path.relpath(path, root)
        in_code = False
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        for i, line in enumerate(lines, 1):
            if line.lstrip().startswith("```"):
                in_code = not in_code
            if not path.startswith(results):
                found = {}
                for pattern, what in HISTORY:
                    m = pattern.search(line)
                    if m and what not in found:
                        found[what] = m.group(0)
                for what, text in found.items():
                    problems.append(f"{rel}:{i}: {what} ('{text}'): history belongs in docs/results/")
            if in_code:
                continue
            targets = [(m.group(1) == "!", m.group(2)) for m in LINK.finditer(line)]
            targets += [(True, m.group(1)) for m in HTML_IMG.finditer(line)]
            for image, target in targets:
                if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                    continue  # a URL, or an anchor in this page
                file = os.path.normpath(os.path.join(os.path.dirname(path), target.split("#")[0]))
                if not os.path.exists(file):
                    problems.append(f"{rel}:{i}: '{target}' does not resolve")
                elif image and os.path.getsize(file) >= MAX_IMAGE_BYTES:
                    problems.append(f"{rel}:{i}: '{target}' is {os.path.getsize(file) // 1000} KB (under 300 KB)")
    return problems


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    problems = check(root)
    for p in problems:
        print(p)
    if not problems:
        print(f"check-docs: {len(markdown_files(root))} pages: length, history and links ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
