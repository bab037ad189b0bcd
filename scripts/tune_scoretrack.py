#!/usr/bin/env python3
"""Tunes the Kalman tracker preset with `scoretrack sweep`, stage by stage (coordinate descent).

Each stage sweeps a small grid on the tuning set. Stages over per-class keys take, for every tracked output
class, the row with that class's best AMOTA (classes are evaluated independently, so one sweep gives seven
per-class optima) and write it into the per-class tables of the "kalman" object; stages over shared keys
take the row with the best mean AMOTA. Each stage starts from the config the previous one produced.

Usage: scripts/tune_scoretrack.py --data DIR --base BASE.json --work WORKDIR --out PRESET.json [--jobs N]
"""
import argparse
import csv
import json
import os
import subprocess
import sys

CLASSES = ["bicycle", "bus", "car", "motorcycle", "pedestrian", "trailer", "truck"]

# (name, per_class, grid); grid values as `sweep --grid` takes them.
STAGES = [
    ("lifecycle", False,
     {"decay": "0.1,0.15,0.2", "activation_threshold": "1.0,0.5,0.3"}),
    ("pre-processing and two stages", True,
     {"kalman.score_floor": "0,0.15", "kalman.high_score": "0,0.2,0.3,0.4", "kalman.nms_iou": "1,0.5"}),
    ("cost and gate", True,
     {"kalman.cost": "centre,mahalanobis,giou", "kalman.gate": "1,1.5,2,4,9,13"}),
    ("motion model and velocity noise", True,
     {"kalman.motion": "cv,ctrv", "kalman.r_vel": "0.4,1.0"}),
]


def typed(v):
    for cast in (int, float):
        try:
            return cast(v)
        except ValueError:
            pass
    return v


def sweep(binary, data, config, grid, out, jobs):
    cmd = [binary, "-q", "sweep", "--detections", os.path.join(data, "detections.json"), "--dataroot", data,
           "--version", "v1.0-trainval", "--split", "val", "--config", config, "--jobs", str(jobs), "--out", out]
    for name, values in grid.items():
        cmd += ["--grid", f"{name}={values}"]
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "results.csv")) as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--base", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "scoretrack"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    with open(a.base) as f:
        config = json.load(f)
    for k, (title, per_class, grid) in enumerate(STAGES):
        path = os.path.join(a.work, f"stage{k}.json")
        with open(path, "w") as f:
            json.dump(config, f, indent=2)
        rows = sweep(a.binary, a.data, path, grid, os.path.join(a.work, f"stage{k}"), a.jobs)
        best = max(rows, key=lambda r: float(r["amota"]))
        print(f"stage {k} ({title}): best mean row amota {float(best['amota']):.4f}", flush=True)
        if per_class:
            kal = config.setdefault("kalman", {})
            for cls in CLASSES:
                row = max(rows, key=lambda r: float(r["amota." + cls]))
                for name in grid:
                    key = name.split(".", 1)[1]
                    table = kal.get(key)
                    if not isinstance(table, dict):
                        kal[key] = table = {} if table is None else {c: table for c in CLASSES}
                    table[cls] = typed(row[name])
                print(f"  {cls}: amota {float(row['amota.' + cls]):.4f} with "
                      + ", ".join(f"{n}={row[n]}" for n in grid), flush=True)
        else:
            for name in grid:
                value = typed(best[name])
                if name.startswith("kalman."):
                    config.setdefault("kalman", {})[name.split(".", 1)[1]] = value
                else:
                    config[name] = value
            print("  " + ", ".join(f"{n}={best[n]}" for n in grid), flush=True)
    with open(a.out, "w") as f:
        json.dump(config, f, indent=2)
        f.write("\n")
    print("wrote", a.out)


if __name__ == "__main__":
    sys.exit(main())
