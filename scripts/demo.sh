#!/usr/bin/env bash
# Installs what is missing, builds Release, tracks data_samples/ with the count-based baseline and the
# score-refinement preset, evaluates both with the nuScenes tracking metrics, and prints a summary.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
BUILD_DIR=${BUILD_DIR:-$root/build} BUILD_TYPE=Release "$root/scripts/build.sh" -DSCORETRACK_BUILD_TESTS=OFF
bin=${BUILD_DIR:-$root/build}/scoretrack
data=$root/data_samples
out=${DEMO_OUT:-$root/out/demo}
mkdir -p "$out"
for preset in cbmot-count cbmot-score; do
  echo "== track + eval with configs/$preset.json"
  "$bin" track --detections "$data/detections.json" --dataroot "$data" --version v1.0-trainval --split val \
    --config "$root/configs/$preset.json" --output "$out/tracks-$preset.json"
  "$bin" eval --results "$out/tracks-$preset.json" --dataroot "$data" --version v1.0-trainval --split val \
    --output-dir "$out/eval-$preset"
done
echo
echo "== summary (data_samples/: $(grep -c '"token"' "$data/v1.0-trainval/scene.json") scenes; see data_samples/README.md)"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
rows = [(p, json.load(open(f"{out}/eval-{p}/metrics_summary.json"))) for p in ("cbmot-count", "cbmot-score")]
print(f"{'preset':<14}{'AMOTA':>8}{'AMOTP':>8}{'MOTA':>8}{'recall':>8}{'IDS':>7}{'FRAG':>7}")
for p, m in rows:
    print(f"{p:<14}{m['amota']:8.3f}{m['amotp']:8.3f}{m['mota']:8.3f}{m['recall']:8.3f}{m['ids']:7.0f}{m['frag']:7.0f}")
print(f"outputs in {out}")
PY
