#!/usr/bin/env bash
# Measures the association options of `persist` against the paper's rule on the simulated OIS scenes
# (`simulate --ois`, seeds 1-5 pooled), at the default sensor noise and at a noisier setting: label
# consistency per distance bin (all sequences and the chair approaches alone) and map purity.
# Usage: scripts/persist_options_table.sh [BINARY]   (default build/scoretrack)
# NOISY="--centroid-noise-scale 3 --odometry-drift 0.006" and SEEDS="1 2 3 4 5" can be overridden.
set -euo pipefail
bin=${1:-build/scoretrack}
seeds=${SEEDS:-1 2 3 4 5}
noisy=${NOISY:---centroid-noise-scale 3 --odometry-drift 0.006}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

declare -A configs=(
  [paper]='{"preset": "ois"}'
  [gate-iou]='{"gate_3d": "iou"}'
  [gate-centre]='{"gate_3d": "centre_distance"}'
  [refine]='{"position_update": "weighted_mean"}'
  [merge]='{"merge_overlapping": true}'
  [merge-0.1-min0.3]='{"merge_overlapping": true, "merge_min_iou": 0.1, "overlap_min_extent": 0.3}'
  [gate-iou-min0.3]='{"gate_3d": "iou", "overlap_min_extent": 0.3}'
  [refine+merge]='{"position_update": "weighted_mean", "merge_overlapping": true}'
  [ois-clean]="$(cat "$root/configs/ois-clean.json")"
)
order=(paper gate-iou gate-centre gate-iou-min0.3 refine merge merge-0.1-min0.3 refine+merge ois-clean)
for name in "${order[@]}"; do echo "${configs[$name]}" > "$work/$name.json"; done

for setting in default noisy; do
  for seed in $seeds; do
    args=()
    [[ $setting == noisy ]] && read -r -a args <<< "$noisy"
    "$bin" -q simulate --ois --out "$work/$setting-$seed" --seed "$seed" "${args[@]}"
    for name in "${order[@]}"; do
      "$bin" -q persist --input "$work/$setting-$seed/ois_frames.json" --eval "$work/$setting-$seed/ois_ground_truth.json" \
        --config "$work/$name.json" --eval-json "$work/$setting-$seed/$name.eval.json" > /dev/null
    done
  done
done

python3 - "$work" "$seeds" "${order[@]}" <<'PY'
import json, sys
work, seeds, names = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
def pooled(setting, name, chairs_only):
    bins, purity = None, {}
    for seed in seeds:
        r = json.load(open(f"{work}/{setting}-{seed}/{name}.eval.json"))
        seqs = [s for s in r["sequences"] if not chairs_only or s["name"].startswith("chair")]
        for s in seqs:
            if bins is None: bins = [[b["from"], b["to"], 0, 0, 0] for b in s["bins"]]
            for i, b in enumerate(s["bins"]):
                bins[i][2] += b["counts"]["frames"]; bins[i][3] += b["counts"]["ois_correct"]; bins[i][4] += b["counts"]["baseline_correct"]
            for k in ("true_objects", "map_objects", "exactly_one", "duplicates", "false_positives"):
                purity[k] = purity.get(k, 0) + s["purity"][k]
        if not chairs_only:
            a = r["all"]
            purity["all"] = [x + y for x, y in zip(purity.get("all", [0, 0, 0]), [a["frames"], a["ois_correct"], a["baseline_correct"]])]
    return bins, purity
for setting in ("default", "noisy"):
    for chairs_only in (False, True):
        title = "all sequences" if not chairs_only else "the three chair approaches"
        print(f"\n{setting} sensor noise, {title}, seeds {' '.join(seeds)} pooled: OIS label consistency per distance bin (m), map purity")
        b0, _ = pooled(setting, names[0], chairs_only)
        head = "| rule | " + " | ".join(f"{b[0]:.1f}-{min(b[1], 3.0):.1f}" for b in b0) + " | all | purity | map / true objects | duplicates | fp |"
        print(head); print("|" + "---|" * (head.count("|") - 1))
        for name in names:
            bins, p = pooled(setting, name, chairs_only)
            cells = [f"{100 * b[3] / b[2]:.1f}" if b[2] else "-" for b in bins]
            frames = sum(b[2] for b in bins); correct = sum(b[3] for b in bins)
            allc = f"{100 * p['all'][1] / p['all'][0]:.1f}" if not chairs_only else f"{100 * correct / frames:.1f}"
            print(f"| {name} | " + " | ".join(cells) + f" | {allc} | {100 * p['exactly_one'] / p['true_objects']:.1f} % | {p['map_objects']} / {p['true_objects']} | {p['duplicates']} | {p['false_positives']} |")
        bins, p = pooled(setting, names[0], chairs_only)
        cells = [f"{100 * b[4] / b[2]:.1f}" if b[2] else "-" for b in bins]
        print("| latest-detection baseline | " + " | ".join(cells) + " | | | | | |")
PY
