#!/usr/bin/env bash
# Tracks and evaluates one simulated set (scoretrack simulate --camera-tracks) with the late-fusion variants
# and prints a Markdown table: the camera tracklets alone (relinked), lidar cbmot-score, cbmot-fusion, the
# union-max and intersection baselines, and fusion with Hungarian matching.
# Usage: scripts/fusion_table.sh DATA_DIR   (DATA_DIR holds detections.json, camera_tracks.json and the tables)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK_BIN:-$root/build/scoretrack}
data=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
db=(--dataroot "$data" --version v1.0-trainval --split val)
classes="bicycle bus car motorcycle pedestrian trailer truck"

row() {  # label tracks.json
  "$bin" -q eval --results "$2" "${db[@]}" --output-dir "$work/eval" >/dev/null
  python3 - "$work/eval/metrics_summary.json" "$1" $classes <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cells = [sys.argv[2], "%.3f" % d["amota"], "%.3f" % d["mota"], "%.3f" % d["recall"], str(int(d["ids"]))]
cells += ["%.3f" % d["label_metrics"]["amota"][c] for c in sys.argv[3:]]
print("| " + " | ".join(cells) + " |")
PY
}

printf '| tracks | AMOTA | MOTA | recall | IDS |'
for c in $classes; do printf ' %s |' "$c"; done
printf '\n|---|---|---|---|---|%s\n' "$(for c in $classes; do printf -- '---|'; done)"

# The camera tracklets alone, relinked as the fusion stage relinks them: fused with an empty first source.
echo '{"results": {}, "meta": {}}' >"$work/empty.json"
"$bin" -q fuse --tracks "$work/empty.json" --with "$data/camera_tracks.json" "${db[@]}" \
  --fusion-method union-max --relink cbmot --output "$work/camera.json"
row "camera alone (relinked)" "$work/camera.json"

"$bin" -q track --detections "$data/detections.json" "${db[@]}" --config cbmot-score --output "$work/t.json"
row "lidar cbmot-score" "$work/t.json"

fused() {  # label extra-flags...
  local label=$1
  shift
  "$bin" -q track --detections "$data/detections.json" "${db[@]}" --config cbmot-fusion \
    --fuse "$data/camera_tracks.json" "$@" --output "$work/t.json"
  row "$label" "$work/t.json"
}
fused "cbmot-fusion"
fused "union-max" --fusion-method union-max
fused "intersection" --fusion-method intersection
fused "cbmot-fusion, hungarian matching" --fusion-association hungarian
