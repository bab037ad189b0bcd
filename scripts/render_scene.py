#!/usr/bin/env python3
"""Bird's-eye pictures of one scene from an events file (`scoretrack eval --events FILE`).

  render_scene.py EVENTS --scene NAME [--class car] [--frames A:B] [--trail 5] [--out DIR]

Per frame (DIR/<scene>_<index>.png, 800 x 800 px, centred on the ego within the largest class range
shown): GT boxes as black rectangles, predicted boxes filled in the colour of their track id with the
track's trail over the last --trail frames (both oriented, a tick from the centre to the front; files of
format /1, without box sizes, get a square and a dot), each event as the evaluation counted it at the
class's best-MOTA threshold: TP (grey link from GT to its track), FP (red ring), FN (red cross on the GT
and a red outline), ID switch (magenta star and link). Plus DIR/<scene>_summary.png (1000 x 1000 px, map coordinates): every predicted track over the
scene, GT tracks in grey, the misses and the id switches marked. --frames A:B takes frames A to B-1.

Needs matplotlib. Runs under $SCORETRACK_PYTHON, else /usr/bin/python3 (where Debian's python3-matplotlib
is), else the interpreter that started it: started by another one, it runs itself again under that one.
"""
import argparse
import json
import math
import os
import sys
import zlib


# The interpreter rule, shared by the plotting scripts (plotting_interpreter.py beside this file).
from plotting_interpreter import matplotlib_missing, run_under_scoretrack_python


def track_color(cmap, track):
    return cmap(zlib.crc32(track.encode()) % 20 / 19.0)


def footprint(e, prefix, ex, ey):
    """The box's corners and its front tick relative to the ego, or None without the box keys (format /1)."""
    if prefix + "_wl" not in e:
        return None
    x, y = e[prefix + "_xy"][0] - ex, e[prefix + "_xy"][1] - ey
    w, l = e[prefix + "_wl"]
    c, s = math.cos(e[prefix + "_yaw"]), math.sin(e[prefix + "_yaw"])
    corners = [(x + c * dx - s * dy, y + s * dx + c * dy)
               for dx, dy in ((l / 2, w / 2), (-l / 2, w / 2), (-l / 2, -w / 2), (l / 2, -w / 2))]
    return corners, [(x, y), (x + c * l / 2, y + s * l / 2)]


def parse_frames(text, count):
    if not text:
        return 0, count
    try:
        a, b = text.split(":")
        start = int(a) if a else 0
        stop = int(b) if b else count
    except ValueError:
        sys.exit("render_scene.py: --frames: expected A:B, got '%s'" % text)
    if not 0 <= start < stop <= count:
        sys.exit("render_scene.py: --frames %s: the scene has frames 0 to %d" % (text, count - 1))
    return start, stop


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("events")
    parser.add_argument("--scene", required=True)
    parser.add_argument("--class", dest="cls", help="only this class (default: all evaluated classes)")
    parser.add_argument("--frames", help="A:B, frames A to B-1 (default: all)")
    parser.add_argument("--trail", type=int, default=5, help="frames of track history drawn (default 5)")
    parser.add_argument("--out", default=".")
    # scoretrack draws into a hidden staging folder and moves the pictures to --out only when all are drawn.
    parser.add_argument("--shown-as", help="the folder named in the closing message (default --out)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection, PolyCollection
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
    except ImportError:
        sys.exit(matplotlib_missing("render_scene.py"))
    try:
        with open(args.events) as f:
            log = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit("render_scene.py: %s: %s" % (args.events, e))
    scenes = {s["name"]: s for s in log["scenes"]}
    if args.scene not in scenes:
        sys.exit("render_scene.py: %s: no scene '%s' (has %s)" % (args.events, args.scene, ", ".join(sorted(scenes))))
    if args.cls and args.cls not in log["classes"]:
        sys.exit("render_scene.py: --class %s: not an evaluated class (%s)" % (args.cls, ", ".join(log["classes"])))
    scene = scenes[args.scene]
    frames = scene["frames"]
    start, stop = parse_frames(args.frames, len(frames))
    classes = [args.cls] if args.cls else list(log["classes"])
    extent = max(log["classes"][c]["range"] for c in classes) if classes else 50.0
    cmap = plt.get_cmap("tab20")
    os.makedirs(args.out, exist_ok=True)

    def events(frame):
        return [e for e in frame["events"] if e["class"] in classes]

    history = {}  # track -> [(frame index, x, y)]
    for frame in frames[:stop]:
        for e in events(frame):
            if "track" in e:
                history.setdefault(e["track"], []).append((frame["index"], *e["track_xy"]))

    legend = [Patch(fc="none", ec="k", label="GT box"),
              Patch(fc=track_color(cmap, "legend")[:3] + (0.6,), ec=track_color(cmap, "legend"),
                    label="predicted box (colour = track id)"),
              Line2D([], [], color="0.5", label="TP"),
              Line2D([], [], marker="o", ls="", mfc="none", mec="red", ms=11, label="FP"),
              Line2D([], [], marker="x", ls="", color="red", label="FN (GT box in red)"),
              Line2D([], [], marker="*", ls="", color="magenta", ms=12, label="ID switch")]
    written = 0
    for frame in frames[start:stop]:
        ex, ey = frame["ego_xy"]
        fig, ax = plt.subplots(figsize=(8, 8))
        counts = {"match": 0, "switch": 0, "fp": 0, "fn": 0}
        # Boxes are collected and drawn as one collection per kind (many boxes, one draw call each).
        gt_boxes, gt_edges, track_boxes, track_faces, ticks, tick_colors = [], [], [], [], [], []
        for e in events(frame):
            counts[e["type"]] += 1
            if "gt_xy" in e:
                gx, gy = e["gt_xy"][0] - ex, e["gt_xy"][1] - ey
                box = footprint(e, "gt", ex, ey)
                if box:
                    gt_boxes.append(box[0])
                    gt_edges.append("red" if e["type"] == "fn" else "k")
                    ticks.append(box[1])
                    tick_colors.append("k")
                else:
                    ax.plot(gx, gy, marker="s", ms=8, mfc="none", mec="k", ls="")
            if "track_xy" in e:
                px, py = e["track_xy"][0] - ex, e["track_xy"][1] - ey
                color = track_color(cmap, e["track"])
                trail = [(x - ex, y - ey) for (i, x, y) in history[e["track"]]
                         if frame["index"] - args.trail <= i <= frame["index"]]
                if len(trail) > 1:
                    ax.plot([t[0] for t in trail], [t[1] for t in trail], color=color, lw=1.5, alpha=0.7)
                box = footprint(e, "track", ex, ey)
                if box:
                    track_boxes.append(box[0])
                    track_faces.append(color)
                    ticks.append(box[1])
                    tick_colors.append("0.25")
                else:
                    ax.plot(px, py, marker="o", ms=5, color=color, ls="")
            if e["type"] == "match":
                ax.plot([gx, px], [gy, py], color="0.5", lw=1, zorder=4)
            elif e["type"] == "switch":
                ax.plot([gx, px], [gy, py], color="magenta", lw=1.5, zorder=4)
                ax.plot(gx, gy, marker="*", ms=14, color="magenta", ls="", zorder=4)
            elif e["type"] == "fp":
                ax.plot(px, py, marker="o", ms=11, mfc="none", mec="red", ls="", zorder=4)
            elif e["type"] == "fn":
                ax.plot(gx, gy, marker="x", ms=8, color="red", ls="", zorder=4)
        if track_boxes:
            faces = [c[:3] + (0.6,) for c in track_faces]  # translucent fill, opaque edge
            ax.add_collection(PolyCollection(track_boxes, facecolors=faces, edgecolors=track_faces, lw=1.2,
                                             zorder=2))
        if gt_boxes:
            ax.add_collection(PolyCollection(gt_boxes, facecolors="none", edgecolors=gt_edges, lw=1.2,
                                             zorder=3))
        if ticks:
            ax.add_collection(LineCollection(ticks, colors=tick_colors, lw=1, zorder=3))
        ax.plot(0, 0, marker="^", ms=10, color="k", ls="")
        ax.add_patch(plt.Circle((0, 0), extent, fill=False, ls="--", color="0.7"))
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_aspect("equal")
        ax.set_xlabel("x - ego x (m)")
        ax.set_ylabel("y - ego y (m)")
        ax.set_title("%s frame %d (%s): TP %d  FP %d  FN %d  IDS %d" % (
            args.scene, frame["index"], args.cls or "all classes", counts["match"], counts["fp"], counts["fn"],
            counts["switch"]))
        ax.legend(handles=legend, loc="upper right", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "%s_%03d.png" % (args.scene, frame["index"])), dpi=100)
        plt.close(fig)
        written += 1

    # Summary: the whole scene in map coordinates.
    fig, ax = plt.subplots(figsize=(10, 10))
    gt_tracks, totals = {}, {"match": 0, "switch": 0, "fp": 0, "fn": 0}
    for frame in frames[start:stop]:
        for e in events(frame):
            totals[e["type"]] += 1
            if "gt_xy" in e:
                gt_tracks.setdefault(e["gt"], []).append(e["gt_xy"])
            if e["type"] == "fn":
                ax.plot(*e["gt_xy"], marker=".", ms=4, color="red", ls="")
    for pts in gt_tracks.values():
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color="0.75", lw=4, solid_capstyle="round")
    for track, pts in history.items():
        pts = [p for p in pts if start <= p[0] < stop]
        if pts:
            ax.plot([p[1] for p in pts], [p[2] for p in pts], color=track_color(cmap, track), lw=1.2, marker=".",
                    ms=3)
    for frame in frames[start:stop]:
        for e in events(frame):
            if e["type"] == "switch":
                ax.plot(*e["gt_xy"], marker="*", ms=16, color="magenta", ls="")
    ego = [f["ego_xy"] for f in frames[start:stop]]
    ax.plot([p[0] for p in ego], [p[1] for p in ego], color="k", lw=2, ls="--")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("%s (%s), frames %d-%d: TP %d  FP %d  FN %d  IDS %d" % (
        args.scene, args.cls or "all classes", start, stop - 1, totals["match"], totals["fp"], totals["fn"],
        totals["switch"]))
    ax.legend(handles=[Line2D([], [], color="0.75", lw=4, label="GT track"),
                       Line2D([], [], color="tab:blue", marker=".", label="predicted track (colour = id)"),
                       Line2D([], [], marker=".", ls="", color="red", label="FN"),
                       Line2D([], [], marker="*", ls="", color="magenta", ms=12, label="ID switch"),
                       Line2D([], [], color="k", ls="--", label="ego")], loc="upper right", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "%s_summary.png" % args.scene), dpi=100)
    plt.close(fig)
    print("wrote %d frame pictures and the summary of %s to %s" % (written, args.scene, args.shown_as or args.out))


if __name__ == "__main__":
    run_under_scoretrack_python()
    main()
