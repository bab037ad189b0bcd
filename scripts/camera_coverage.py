#!/usr/bin/env python3
"""How much a second source could add to a tracker: of the ground-truth boxes the tracker matched (TP) and
missed (FN) at each class's best-MOTA threshold (an `eval --events` file), the share that have a box of the
same class within 2 m (the nuScenes matching distance) in the same sample of the second source (a tracking
submission, e.g. the simulated camera tracks). If the second source covered misses as often as hits, its
misses would be independent of the tracker's.

Usage: scripts/camera_coverage.py EVENTS.json CAMERA_TRACKS.json
"""
import json
import math
import sys
from collections import defaultdict


def main():
    events_path, second_path = sys.argv[1:3]
    with open(second_path) as f:
        second = json.load(f)["results"]
    boxes = {token: [(b["tracking_name"], b["translation"][0], b["translation"][1]) for b in sample]
             for token, sample in second.items()}
    with open(events_path) as f:
        events = json.load(f)
    counts = defaultdict(lambda: [0, 0])  # (class, kind) -> [covered, total]
    for scene in events["scenes"]:
        for frame in scene["frames"]:
            near = boxes.get(frame["sample_token"], [])
            for e in frame["events"]:
                kind = {"match": "tp", "switch": "tp", "fn": "fn"}.get(e["type"])
                if kind is None:
                    continue
                x, y = e["gt_xy"]
                covered = any(c == e["class"] and math.hypot(bx - x, by - y) <= 2.0 for c, bx, by in near)
                for key in ((e["class"], kind), ("all", kind)):
                    counts[key][0] += covered
                    counts[key][1] += 1
    print("| class | GT matched by the tracker: covered | GT missed by the tracker: covered |")
    print("|---|---|---|")
    for cls in sorted({c for c, _ in counts}, key=lambda c: (c == "all", c)):
        cells = []
        for kind in ("tp", "fn"):
            covered, total = counts[(cls, kind)]
            cells.append(f"{covered / total:.3f} of {total}" if total else "-")
        print(f"| {cls} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    sys.exit(main())
