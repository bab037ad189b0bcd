#!/usr/bin/env python3
"""Plots of `scoretrack tune --report`: the detector's centre and velocity error and its recall against the
range, and its precision against the score, per class, from DIR/detector_stats.json.

Usage: plot_detector_stats.py detector_stats.json OUT_DIR   (writes OUT_DIR/{errors_vs_range,recall_vs_range,
precision_vs_score}.png). Needs matplotlib. Runs under $SCORETRACK_PYTHON, else /usr/bin/python3 (where
Debian's python3-matplotlib is), else the interpreter that started it.
"""
import json
import os
import sys


# The interpreter rule, shared by the plotting scripts (plotting_interpreter.py beside this file).
from plotting_interpreter import matplotlib_missing, run_under_scoretrack_python


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run_under_scoretrack_python()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(matplotlib_missing("plot_detector_stats.py"))
    with open(sys.argv[1]) as f:
        stats = json.load(f)
    out = sys.argv[2]
    classes = {k: v for k, v in stats["classes"].items() if v["gt"] > 0}

    def centres(bins):
        return [b["from_m"] + 5 for b in bins]

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for name, c in classes.items():
        x = centres(c["by_range"])
        axes[0].plot(x, [b["position_sigma"] for b in c["by_range"]], marker="o", label=name)
        axes[1].plot(x, [b["velocity_sigma"] for b in c["by_range"]], marker="o", label=name)
    axes[0].set(xlabel="range (m)", ylabel="centre error sigma (m)", title="centre error vs range")
    axes[1].set(xlabel="range (m)", ylabel="velocity error sigma (m/s)", title="velocity error vs range")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "errors_vs_range.png"), dpi=100)

    fig, ax = plt.subplots(figsize=(6, 4))
    for name, c in classes.items():
        ax.plot(centres(c["by_range"]), [b["recall"] for b in c["by_range"]], marker="o", label=name)
    ax.set(xlabel="range (m)", ylabel="recall (2 m match)", title="recall vs range", ylim=(0, 1))
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "recall_vs_range.png"), dpi=100)

    fig, ax = plt.subplots(figsize=(6, 4))
    for name, c in classes.items():
        bins = [b for b in c["by_score"] if b["detections"] > 0]
        ax.plot([b["from"] + 0.05 for b in bins], [b["precision"] for b in bins], marker="o", label=name)
    ax.set(xlabel="score", ylabel="precision (2 m match)", title="precision vs score", ylim=(0, 1))
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "precision_vs_score.png"), dpi=100)


if __name__ == "__main__":
    main()
