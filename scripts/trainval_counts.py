#!/usr/bin/env python3
"""Record counts and byte sizes of a `scoretrack simulate --trainval` database against the real v1.0-trainval.

Usage: scripts/trainval_counts.py DIR [VERSION]   (DIR as given to `simulate --trainval --out DIR`)

Prints one row per table: name, the real count, ours, the deviation in percent and the table's bytes;
exits 1 if a table misses the real count by more than 5 %. The tables are streamed in 16 MB blocks, not
parsed: a record is counted by its opening brace. nuScenes records are flat objects (their only nested
values are arrays of numbers or strings) whose strings hold no braces, which the script checks by
counting the closing braces too.
"""
import sys
from pathlib import Path

# v1.0-trainval of nuScenes (the devkit's table sizes; issue 16).
REAL = {
    "scene": 850,
    "sample": 34149,
    "sample_data": 2631083,
    "ego_pose": 2631083,
    "sample_annotation": 1166187,
    "instance": 64386,
    "calibrated_sensor": 10200,
    "log": 68,
    "category": 23,
    "attribute": 8,
    "visibility": 4,
    "sensor": 12,
    "map": 4,
}
TOLERANCE = 0.05


def count_records(path):
    opened = closed = 0
    with open(path, "rb") as f:
        while block := f.read(1 << 24):
            opened += block.count(b"{")
            closed += block.count(b"}")
    if opened != closed:
        sys.exit(f"{path}: {opened} '{{' but {closed} '}}': not a table of flat records")
    return opened


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[2])
    root = Path(sys.argv[1])
    tables = root / (sys.argv[2] if len(sys.argv) == 3 else "v1.0-trainval")
    if not tables.is_dir():
        sys.exit(f"{tables}: no such database folder")
    print(f"{'table':<18} {'real':>10} {'ours':>10} {'deviation':>10} {'MB':>10}")
    failed = []
    total = 0
    for name, real in REAL.items():
        path = tables / f"{name}.json"
        if not path.is_file():
            sys.exit(f"{path}: missing")
        ours = count_records(path)
        size = path.stat().st_size
        total += size
        deviation = (ours - real) / real
        if abs(deviation) > TOLERANCE:
            failed.append(name)
        print(f"{name:<18} {real:>10} {ours:>10} {deviation * 100:>+9.2f}% {size / 1e6:>10.2f}")
    print(f"{'tables':<18} {'':>10} {'':>10} {'':>10} {total / 1e6:>10.2f}")
    for extra in ("detections.json", "frames_meta.json"):
        if (root / extra).is_file():
            print(f"{extra:<18} {'':>10} {'':>10} {'':>10} {(root / extra).stat().st_size / 1e6:>10.2f}")
    if failed:
        print(f"more than {TOLERANCE:.0%} off: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
