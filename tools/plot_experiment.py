#!/usr/bin/python3
"""Plots of `emnav experiment` from DIR/results.csv (and each run's metrics.jsonl), drawn by
Debian's python3-matplotlib: run it with /usr/bin/python3 (the python3 first on PATH may lack
Debian's packages).
  DIR/plots/gap.png              per strategy: val_seen vs test (VLN SR, NDH progress), mean over seeds
  DIR/plots/learning_curves.png  val_unseen per evaluation, per configuration, seeds as thin lines
  DIR/plots/vln_fraction.png     fixed-paths runs: NDH progress (test, val_unseen) against the VLN fraction
Usage: /usr/bin/python3 tools/plot_experiment.py DIR"""
import csv
import json
import os
import re
import sys
from collections import defaultdict


def main(d):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("emnav: warning: no plots: python3-matplotlib is missing (tools/install-deps.sh); tables written",
              file=sys.stderr)
        return 0
    rows = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
    out = os.path.join(d, "plots")
    os.makedirs(out, exist_ok=True)
    # Seen/unseen gap per strategy.
    vals = defaultdict(list)  # (config, task, split) -> per-seed values
    runs = {}
    for r in rows:
        if r["agent"] != "agent" or r["house"] != "*":
            continue
        metric = "sr" if r["task"] == "vln" else "progress"
        if r[metric]:
            vals[(r["config"], r["task"], r["split"])].append(float(r[metric]))
        runs[r["run"]] = r["config"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, task, label in zip(axes, ["vln", "ndh"], ["VLN SR", "NDH progress (m)"]):
        configs = sorted({c for (c, t, s) in vals if t == task})
        for k, split in enumerate(["val_seen", "test"]):
            means = [sum(vals[(c, task, split)]) / max(1, len(vals[(c, task, split)])) for c in configs]
            ax.bar([i + 0.4 * k for i in range(len(configs))], means, width=0.4, label=split)
            for i, c in enumerate(configs):
                ax.plot([i + 0.4 * k] * len(vals[(c, task, split)]), vals[(c, task, split)], "k.", ms=3)
        ax.set_xticks([i + 0.2 for i in range(len(configs))])
        ax.set_xticklabels(configs, rotation=30, ha="right", fontsize=8)
        ax.set_title(label + ": seen (val_seen) vs unseen (test)")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gap.png"), dpi=100)
    # Learning curves from each run's metrics.jsonl.
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    colours = {}
    for run, config in sorted(runs.items()):
        path = os.path.join(d, "runs", run, "metrics.jsonl")
        if not os.path.exists(path):
            continue
        curves = defaultdict(list)
        for line in open(path):
            m = json.loads(line)
            if m.get("split") == "val_unseen":
                key = "spl" if m["task"] == "vln" else "progress"
                curves[m["task"]].append((m["iteration"], m["metrics"].get(key, 0.0)))
        for ax, task in zip(axes, ["vln", "ndh"]):
            if curves[task]:
                xs, ys = zip(*curves[task])
                colour = colours.setdefault(config, "C%d" % (len(colours) % 10))
                ax.plot(xs, ys, color=colour, lw=0.8, label=config if config not in ax.get_legend_handles_labels()[1] else None)
    for ax, title in zip(axes, ["VLN SPL, val_unseen", "NDH progress (m), val_unseen"]):
        ax.set_title(title)
        ax.set_xlabel("iteration")
        if ax.get_legend_handles_labels()[1]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "learning_curves.png"), dpi=100)
    written = ["gap", "learning_curves"]
    # NDH progress against the VLN fraction (the fixed-paths plan's runs: vln-fraction=F in the run name).
    by_fraction = defaultdict(list)  # (split, fraction) -> per-seed progress
    for r in rows:
        m = re.search(r"vln-fraction=([0-9.]+)", r["run"])
        if m and r["agent"] == "agent" and r["house"] == "*" and r["task"] == "ndh" and r["progress"]:
            by_fraction[(r["split"], float(m.group(1)))].append(float(r["progress"]))
    if by_fraction:
        fig, ax = plt.subplots(figsize=(6, 4))
        for split in ["val_unseen", "test"]:
            xs = sorted(f for (s, f) in by_fraction if s == split)
            if not xs:
                continue
            means = [sum(by_fraction[(split, f)]) / len(by_fraction[(split, f)]) for f in xs]
            line, = ax.plot(xs, means, marker="o", label=split)
            for f in xs:
                ax.plot([f] * len(by_fraction[(split, f)]), by_fraction[(split, f)], ".", color=line.get_color(), ms=3)
        ax.set_xlabel("VLN fraction of the training paths")
        ax.set_ylabel("NDH progress (m)")
        ax.set_title("Fixed number of paths: NDH progress vs VLN fraction")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "vln_fraction.png"), dpi=100)
        written.append("vln_fraction")
    print("wrote %s/{%s}.png" % (out, ",".join(written)))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
