#!/usr/bin/env python3
"""Plots of a `scoretrack sweep` directory (results.csv), as PNG.

  plot_sweep.py SWEEP_DIR --x decay [--metric amota] [--by score_update] [--out decay.png]
      a metric against one parameter; with --by, one line per value of a second parameter.
      Other parameters are reduced by taking the best value of the metric (or --fix NAME=VALUE).
  plot_sweep.py SWEEP_DIR --x decay --y score_update [--metric amota] [--out heat.png]
      a heatmap of the metric over two parameters (best over the others).

Needs matplotlib. Runs under $SCORETRACK_PYTHON, else /usr/bin/python3 (where Debian's python3-matplotlib
is), else the interpreter that started it: started by another one, it runs itself again under that one.
"""
import argparse
import csv
import math
import os
import sys


# The interpreter rule, shared by the plotting scripts (plotting_interpreter.py beside this file).
from plotting_interpreter import matplotlib_missing, run_under_scoretrack_python

LOWER_IS_BETTER = {"amotp", "motp", "ml", "faf", "fp", "fn", "ids", "frag", "tid", "lgd", "idfp", "idfn"}


def read_rows(sweep_dir):
    path = os.path.join(sweep_dir, "results.csv")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def as_float(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def sort_key(value):
    v = as_float(value)
    return (0, v, "") if not math.isnan(v) else (1, 0.0, value)


def best(values, metric):
    finite = [v for v in values if not math.isnan(v)]
    if not finite:
        return math.nan
    return min(finite) if metric in LOWER_IS_BETTER else max(finite)


def reduce(rows, keys, metric):
    """Best metric per combination of `keys` over all other parameters."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(as_float(r[metric]))
    return {k: best(v, metric) for k, v in groups.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--x", required=True, help="parameter on the x axis")
    ap.add_argument("--y", help="second parameter: draw a heatmap")
    ap.add_argument("--by", help="one line per value of this parameter (line plot only)")
    ap.add_argument("--metric", default="amota", help="column of results.csv, e.g. amota, mota, amota.car")
    ap.add_argument("--fix", action="append", default=[], help="NAME=VALUE: keep only rows with this value")
    ap.add_argument("--out", help="PNG to write (default SWEEP_DIR/<metric>_<x>[_<y>].png)")
    args = ap.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(matplotlib_missing("plot_sweep.py"))

    rows = read_rows(args.sweep_dir)
    if not rows:
        sys.exit("no rows in " + args.sweep_dir)
    for name in [args.x, args.y, args.by, args.metric]:
        if name and name not in rows[0]:
            sys.exit(f"unknown column '{name}'; columns: {', '.join(rows[0].keys())}")
    for fix in args.fix:
        name, _, value = fix.partition("=")
        rows = [r for r in rows if r.get(name) == value]
    if not rows:
        sys.exit("no rows left after --fix")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    if args.y:
        table = reduce(rows, [args.x, args.y], args.metric)
        xs = sorted({k[0] for k in table}, key=sort_key)
        ys = sorted({k[1] for k in table}, key=sort_key)
        grid = [[table.get((x, y), math.nan) for x in xs] for y in ys]
        cmap = "viridis_r" if args.metric.split(".")[0] in LOWER_IS_BETTER else "viridis"
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap=cmap)
        ax.set_xticks(range(len(xs)), xs)
        ax.set_yticks(range(len(ys)), ys)
        ax.set_ylabel(args.y)
        for i, line in enumerate(grid):
            for j, v in enumerate(line):
                if not math.isnan(v):
                    ax.text(j, i, f"{v:.3f}", ha="center", va="center", fontsize=7, color="w")
        fig.colorbar(im, ax=ax, label=args.metric)
        default = f"{args.metric}_{args.x}_{args.y}.png"
    else:
        keys = [args.x] + ([args.by] if args.by else [])
        table = reduce(rows, keys, args.metric)
        series = sorted({k[1] for k in table}, key=sort_key) if args.by else [None]
        for s in series:
            pts = sorted(((k[0], v) for k, v in table.items() if not args.by or k[1] == s), key=lambda p: sort_key(p[0]))
            numeric = all(not math.isnan(as_float(p[0])) for p in pts)
            xs = [as_float(p[0]) if numeric else i for i, p in enumerate(pts)]
            ax.plot(xs, [p[1] for p in pts], marker="o", label=f"{args.by}={s}" if args.by else None)
            if not numeric:
                ax.set_xticks(xs, [p[0] for p in pts])
        ax.set_ylabel(args.metric + " (best over other parameters)")
        ax.grid(True, alpha=0.3)
        if args.by:
            ax.legend()
        default = f"{args.metric}_{args.x}{'_by_' + args.by if args.by else ''}.png"
    ax.set_xlabel(args.x)
    ax.set_title(f"{args.metric} — {os.path.basename(os.path.normpath(args.sweep_dir))}")
    fig.tight_layout()
    out = args.out or os.path.join(args.sweep_dir, default)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, out)  # atomic, like the sweep's own outputs
    print(out)


if __name__ == "__main__":
    run_under_scoretrack_python()
    main()
