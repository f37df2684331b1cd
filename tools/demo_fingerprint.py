#!/usr/bin/python3
"""Fingerprints an `emnav demo` folder, stage by stage, so that a refactoring can show the demo's
behaviour unchanged: one md5 per stage over its outputs, with what legitimately differs between
two runs left out (wall times, speeds, and the folder's own path, written as DIR).

  tools/demo_fingerprint.py DIR            one line per stage: md5 and file count
  tools/demo_fingerprint.py DIR --files    one line per file

Two demo folders made by the same code from the same seed print the same lines."""
import hashlib
import json
import os
import re
import sys

# Keys whose values are timings or speeds (they vary from run to run).
TIMING = re.compile(r"(^|_)(ms|seconds|secs|s|per_second|time|timings|wall|elapsed)(_|$)|_ms$|_s$|^seconds")

STAGES = [
    ("houses", "houses", r"(house\.glb|\.semantics\.json|house\.json|plan\.png|houses\.json)$"),
    ("graphs", "tasks/graphs", r"_(connectivity|graph)\.json$"),
    ("tasks", "tasks", r"^(R2R|NDH)_.*\.json$|^vocab_.*\.txt$|^splits\.json$|^stats\.json$"),
    ("features", "features", r"^features\.bin$|^vision_report\.json$"),
    ("training", "run", r"^(train|metrics)\.jsonl$|^vocab\.json$|^best\.json$"),
    ("predictions", "run/predictions", r"\.json$"),
    ("summary", ".", r"^summary\.json$"),
]


def scrub(value, root):
    """The value without timing fields, with the demo folder's path replaced by DIR."""
    if isinstance(value, dict):
        return {k: scrub(v, root) for k, v in value.items() if not TIMING.search(k)}
    if isinstance(value, list):
        return [scrub(v, root) for v in value]
    if isinstance(value, str):
        return value.replace(root, "DIR")
    return value


def digest(path, root):
    with open(path, "rb") as f:
        data = f.read()
    name = os.path.basename(path)
    if name.endswith(".json") or name.endswith(".jsonl"):
        text = data.decode("utf-8")
        if name.endswith(".jsonl"):
            lines = [json.dumps(scrub(json.loads(l), root), sort_keys=True) for l in text.splitlines() if l.strip()]
            data = "\n".join(lines).encode()
        else:
            data = json.dumps(scrub(json.loads(text), root), sort_keys=True).encode()
    elif name == "features.bin":
        # A JSON header line (which names the source paths), then the raw floats.
        nl = data.index(b"\n") if b"\n" in data[:65536] else -1
        if nl > 0:
            try:
                header = json.dumps(scrub(json.loads(data[:nl]), root), sort_keys=True).encode()
                data = header + data[nl:]
            except ValueError:
                pass
        data = data.replace(root.encode(), b"DIR")
    return hashlib.md5(data).hexdigest()


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) >= 2 else 2
    root = os.path.abspath(sys.argv[1])
    per_file = "--files" in sys.argv[2:]
    if not os.path.isdir(root):
        print(f"demo_fingerprint: {root}: no such folder", file=sys.stderr)
        return 1
    for stage, sub, pattern in STAGES:
        base = os.path.join(root, sub)
        files = []
        for dirpath, dirnames, filenames in os.walk(base):
            if sub == "." and dirpath != base:
                continue
            if stage == "tasks" and dirpath != base:
                continue
            for fn in filenames:
                rel = os.path.relpath(os.path.join(dirpath, fn), base)
                if re.search(pattern, fn):
                    files.append(rel)
        files.sort()
        total = hashlib.md5()
        for rel in files:
            d = digest(os.path.join(base, rel), root)
            total.update(f"{rel} {d}\n".encode())
            if per_file:
                print(f"{stage:12s} {d}  {rel}")
        print(f"{stage:12s} {total.hexdigest()}  {len(files)} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
