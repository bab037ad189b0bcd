#!/usr/bin/env python3
"""Detection statistics of a detections.json against a simulated (or real) nuScenes database.

Prints, per detection class, what the nuScenes detection benchmark reports for a detector: AP (mean over the
0.5/1/2/4 m centre-distance thresholds, the benchmark's min recall/precision 0.1 rule), recall at the file's
lowest score, ATE and AVE of the true positives at 2 m, and the number of false positives per sample above
scores 0.3 and 0.5. Ground truth: the annotations of the samples in the file with at least one lidar or radar
point inside the class range of the detection benchmark (bike-rack filter not applied). The simulator's
calibration table in docs/simulator.md compares these figures with published CenterPoint val results.

Usage: scripts/detector_stats.py DATAROOT [--version v1.0-trainval] [--detections FILE] [--max-samples N]
Needs only numpy.
"""
import argparse
import json
import os
import sys

try:
    import numpy as np
except ImportError:
    sys.exit("detector_stats.py needs numpy: apt-get install python3-numpy")

CATEGORY_TO_CLASS = {
    "vehicle.car": "car", "vehicle.truck": "truck", "vehicle.bus.bendy": "bus", "vehicle.bus.rigid": "bus",
    "vehicle.trailer": "trailer", "vehicle.construction": "construction_vehicle",
    "human.pedestrian.adult": "pedestrian", "human.pedestrian.child": "pedestrian",
    "human.pedestrian.construction_worker": "pedestrian", "human.pedestrian.police_officer": "pedestrian",
    "vehicle.motorcycle": "motorcycle", "vehicle.bicycle": "bicycle",
    "movable_object.trafficcone": "traffic_cone", "movable_object.barrier": "barrier",
}
CLASS_RANGE = {"car": 50, "truck": 50, "bus": 50, "trailer": 50, "construction_vehicle": 50, "pedestrian": 40,
               "motorcycle": 40, "bicycle": 40, "traffic_cone": 30, "barrier": 30}
CLASSES = list(CLASS_RANGE)


def load(root, version, name):
    with open(os.path.join(root, version, name + ".json")) as f:
        return json.load(f)


def ground_truth(root, version, samples):
    sample = {s["token"]: s for s in load(root, version, "sample")}
    ego = {e["token"]: e for e in load(root, version, "ego_pose")}
    ego_of_sample = {}
    for sd in load(root, version, "sample_data"):
        if sd["is_key_frame"] and sd["filename"].startswith("samples/LIDAR_TOP"):
            ego_of_sample[sd["sample_token"]] = ego[sd["ego_pose_token"]]["translation"]
    category = {c["token"]: c["name"] for c in load(root, version, "category")}
    instance_class = {i["token"]: CATEGORY_TO_CLASS.get(category[i["category_token"]])
                      for i in load(root, version, "instance")}
    annotations = {a["token"]: a for a in load(root, version, "sample_annotation")}
    gt = {s: [] for s in samples}
    for a in annotations.values():
        s = a["sample_token"]
        cls = instance_class[a["instance_token"]]
        if s not in gt or cls is None or a["num_lidar_pts"] + a["num_radar_pts"] == 0:
            continue
        e = ego_of_sample[s]
        if np.hypot(a["translation"][0] - e[0], a["translation"][1] - e[1]) > CLASS_RANGE[cls]:
            continue
        # The devkit's box_velocity: centre difference of the neighbouring annotations.
        prev = annotations.get(a["prev"]) if a["prev"] else None
        nxt = annotations.get(a["next"]) if a["next"] else None
        first, last = prev or a, nxt or a
        dt = (sample[last["sample_token"]]["timestamp"] - sample[first["sample_token"]]["timestamp"]) * 1e-6
        v = ((np.array(last["translation"][:2]) - np.array(first["translation"][:2])) / dt
             if dt > 0 and dt <= 1.5 * (2 if prev and nxt else 1) else np.array([np.nan, np.nan]))
        gt[s].append((cls, np.array(a["translation"][:2]), v))
    return gt, ego_of_sample


def in_range(ego, cls, xy):
    """The benchmark filters predictions by the same class range as the ground truth."""
    return np.hypot(xy[0] - ego[0], xy[1] - ego[1]) <= CLASS_RANGE[cls]


def accumulate(detections, gt, ego, cls, threshold):
    """Greedy matching by descending score as the detection benchmark does (matches in one sample do not
    depend on other samples, so each sample is matched on its own); returns per-detection TP flags and
    scores in descending score order, the GT count, and the errors of the TPs."""
    tp_all, score_all, trans_err, vel_err = [], [], [], []
    n_gt = 0
    for s, dets in detections.items():
        mine = [d for d in dets if d["detection_name"] == cls and in_range(ego[s], cls, d["translation"])]
        g = [b for b in gt[s] if b[0] == cls]
        n_gt += len(g)
        if not mine:
            continue
        mine.sort(key=lambda d: -d["detection_score"])
        xy = np.array([d["translation"][:2] for d in mine])
        if g:
            gxy = np.array([b[1] for b in g])
            dist = np.hypot(xy[:, None, 0] - gxy[None, :, 0], xy[:, None, 1] - gxy[None, :, 1])
        taken = np.zeros(len(g), bool)
        for i, d in enumerate(mine):
            ok, te, ve = False, np.nan, np.nan
            if g:
                row = np.where(taken, np.inf, dist[i])
                j = int(np.argmin(row))
                if row[j] < threshold:
                    ok = True
                    taken[j] = True
                    te = row[j]
                    gv = g[j][2]
                    ve = np.hypot(gv[0] - d["velocity"][0], gv[1] - d["velocity"][1])
            trans_err.append(te if ok else np.nan)
            vel_err.append(ve if ok else np.nan)
            tp_all.append(ok)
            score_all.append(d["detection_score"])
    order = np.argsort(-np.array(score_all), kind="stable")
    return (np.array(tp_all, bool)[order], np.array(score_all)[order], n_gt, np.array(trans_err)[order],
            np.array(vel_err)[order])


def tp_metric(tp, errors, n_gt):
    """The detection benchmark's TP error: the cumulative mean of the TPs' errors in score order,
    interpolated on the 101-point recall grid and averaged from recall 0.1 to the maximum recall."""
    if n_gt == 0 or not tp.any():
        return float("nan")
    e = errors[tp]
    ok = np.isfinite(e)
    cum = np.cumsum(np.where(ok, e, 0)) / np.maximum(np.cumsum(ok), 1)
    rec = np.cumsum(tp)[tp] / n_gt
    grid = np.linspace(0, 1, 101)
    vals = np.interp(grid, rec, cum, right=np.nan)
    last = int(np.floor(rec[-1] * 100))
    return float(np.nanmean(vals[10:last + 1])) if last >= 10 else float("nan")


def average_precision(tp, n_gt):
    if n_gt == 0 or len(tp) == 0:
        return float("nan")
    ctp = np.cumsum(tp)
    prec = ctp / np.arange(1, len(tp) + 1)
    rec = ctp / n_gt
    grid = np.linspace(0, 1, 101)
    p = np.interp(grid, rec, prec, right=0)
    p = p[11:] - 0.1  # min recall 0.1, min precision 0.1
    p[p < 0] = 0
    return float(np.mean(p)) / 0.9


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dataroot")
    ap.add_argument("--version", default="v1.0-trainval")
    ap.add_argument("--detections")
    ap.add_argument("--max-samples", type=int, default=0)
    args = ap.parse_args()
    with open(args.detections or os.path.join(args.dataroot, "detections.json")) as f:
        detections = json.load(f)["results"]
    if args.max_samples:
        detections = dict(list(detections.items())[: args.max_samples])
    gt, ego = ground_truth(args.dataroot, args.version, detections.keys())
    n = len(detections)
    print(f"{n} samples")
    print(f"{'class':22s} {'GT':>7s} {'AP':>6s} {'AP@2m':>6s} {'recall':>6s} {'ATE':>6s} {'AVE':>6s} "
          f"{'FP>.3':>6s} {'FP>.5':>6s}  (FP per sample, at 2 m)")
    for cls in CLASSES:
        aps = []
        for th in (0.5, 1.0, 2.0, 4.0):
            tp, scores, n_gt, te, ve = accumulate(detections, gt, ego, cls, th)
            aps.append(average_precision(tp, n_gt))
            if th == 2.0:
                recall = tp.sum() / n_gt if n_gt else float("nan")
                fp3 = np.sum(~tp & (scores > 0.3)) / n
                fp5 = np.sum(~tp & (scores > 0.5)) / n
                ate, ave = tp_metric(tp, te, n_gt), tp_metric(tp, ve, n_gt)
                ap2 = aps[-1]
        print(f"{cls:22s} {n_gt:7d} {np.mean(aps):6.3f} {ap2:6.3f} {recall:6.3f} {ate:6.3f} {ave:6.3f} "
              f"{fp3:6.2f} {fp5:6.2f}")


if __name__ == "__main__":
    main()
