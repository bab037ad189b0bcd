#!/usr/bin/env python3
"""The nuScenes devkit's metric curves (render_curves) from a `scoretrack eval` output directory.

  render_curves.py EVAL_DIR [--out DIR] [--dpi 100]

Reads EVAL_DIR/metrics_details.json (the per-threshold arrays) and metrics_summary.json (AMOTA per
class, the class colours and names, min_recall) and writes, like the devkit's TrackingEval.render, one PNG
per metric against recall with a line per class (motar, motp, mota, recall, mt, ml, faf, tp, fp, fn, ids,
frag, tid, lgd) and summary.png with all of them; the legends give each class's AMOTA. Unreached recall
targets are left out, as the devkit does; classes without GT are skipped. One metric figure is 7.5 x 5 in
(750 x 500 px at the default dpi), the summary 15 x 35 in at half the dpi.

Needs matplotlib. Runs under $SCORETRACK_PYTHON, else /usr/bin/python3 (where Debian's python3-matplotlib
is), else the interpreter that started it: started by another one, it runs itself again under that one.
The Python package ships this file as scoretrack._render_curves (TrackingEval.main(render_curves=True)).
"""
import argparse
import json
import math
import os
import sys


# The interpreter rule, shared by the plotting scripts (plotting_interpreter.py beside this file; in the
# pip package, where this file is scoretrack._render_curves, scoretrack._plotting_interpreter).
if __package__:
    from ._plotting_interpreter import matplotlib_missing, run_under_scoretrack_python
else:
    from plotting_interpreter import matplotlib_missing, run_under_scoretrack_python

METRICS = ["motar", "motp", "mota", "recall", "mt", "ml", "faf", "tp", "fp", "fn", "ids", "frag", "tid", "lgd"]
LOG_SCALE = {"mt", "ml", "faf", "tp", "fp", "fn", "ids", "frag"}
UNIT_RANGE = {"motar", "recall", "mota"}


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise SystemExit(f"render_curves.py: {path}: {e}")


def setup_axis(ax, metric, min_recall):
    # As the devkit's setup_axis(xlabel='Recall', ylabel=METRIC, xlim=1, show_spines='bottomleft').
    ax.get_xaxis().tick_bottom()
    ax.get_yaxis().tick_left()
    ax.tick_params(labelsize=16)
    ax.spines["top"].set_visible(False)
    ax.spines["right"].set_visible(False)
    ax.set_xlabel("Recall", size=16)
    ax.set_ylabel(metric.upper(), size=16)
    ax.set_xlim(0, 1)
    ax.axvline(x=min_recall, linestyle="--", color=(0, 0, 0, 0.3))


def curve(ax, details, summary, metric):
    cfg = summary["cfg"]
    setup_axis(ax, metric, cfg["min_recall"])
    drawn = False
    for name in sorted(details):
        md = details[name]
        confidence = md["confidence"]
        valid = [i for i, c in enumerate(confidence) if not math.isnan(c)]
        if not valid:
            continue
        first = valid[0]
        amota = summary["label_metrics"]["amota"].get(name, math.nan)
        label = "%s (AMOTA %.3f)" % (cfg["pretty_tracking_names"].get(name, name), amota)
        ax.plot(md["recall_hypo"][first:], md[metric][first:], label=label,
                color=cfg["tracking_colors"].get(name))
        drawn = True
    if metric in LOG_SCALE:
        ax.set_yscale("symlog")
    if metric in UNIT_RANGE:
        ax.set_ylim(0, 1)
    elif metric != "motp":
        ax.set_ylim(bottom=0)
    if drawn:
        ax.legend(loc="upper right", borderaxespad=0)


def render(eval_dir, out=None, dpi=100):
    """Writes the PNGs for EVAL_DIR into OUT (default EVAL_DIR/plots); returns their paths. Raises
    ImportError (with the install command) without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise ImportError(matplotlib_missing("render_curves.py")) from e
    details = load(os.path.join(eval_dir, "metrics_details.json"))
    summary = load(os.path.join(eval_dir, "metrics_summary.json"))
    out = out or os.path.join(eval_dir, "plots")
    os.makedirs(out, exist_ok=True)
    written = []
    for metric in METRICS:
        fig, ax = plt.subplots(1, 1, figsize=(7.5, 5))
        curve(ax, details, summary, metric)
        fig.tight_layout()
        path = os.path.join(out, metric + ".png")
        fig.savefig(path, dpi=dpi)
        plt.close(fig)
        written.append(path)
    ncols = 2
    nrows = int(math.ceil(len(METRICS) / ncols))
    fig, axes = plt.subplots(nrows=nrows, ncols=ncols, figsize=(7.5 * ncols, 5 * nrows))
    for k, metric in enumerate(METRICS):
        curve(axes[k // ncols, k % ncols], details, summary, metric)
    fig.tight_layout()
    path = os.path.join(out, "summary.png")
    fig.savefig(path, dpi=max(1, dpi // 2))
    plt.close(fig)
    written.append(path)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("eval_dir", help="an eval --output-dir (metrics_details.json, metrics_summary.json)")
    parser.add_argument("--out", help="folder for the PNGs (default EVAL_DIR/plots)")
    parser.add_argument("--dpi", type=int, default=100)
    # scoretrack draws into a hidden staging folder and moves the PNGs to --out only when all are drawn.
    parser.add_argument("--shown-as", help="the folder named in the closing message (default: the PNGs' folder)")
    args = parser.parse_args()
    try:
        written = render(args.eval_dir, args.out, args.dpi)
    except ImportError as e:
        sys.exit("render_curves.py: %s" % e)
    print("wrote %d PNGs to %s" % (len(written), args.shown_as or os.path.dirname(written[0])))


if __name__ == "__main__":
    run_under_scoretrack_python()
    main()
