#!/usr/bin/env bash
# Benchmark of `scoretrack track` on a val-scale detection file (150 scenes x 40 samples x 500 boxes,
# about 1.3 GB), generated once by `scoretrack simulate` and cached. Prints wall seconds, input MB/s and
# peak RSS of the whole command for each preset (scoretrack: the Kalman tracker), next to the same-run baseline of reading the file once
# (`cat > /dev/null`, the I/O floor). Targets: at most 4 s wall and 300 MB peak RSS; the fusion preset
# (with the val-scale camera tracks) at most 1 s more than cbmot-score.
# Usage: scripts/bench_track.sh [DATA_DIR]      (BASELINE_PYTHON=1 adds Python's json.load)
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_build
bench_data "${1:-}"
bench_camera_tracks
det=$data/detections.json
mb=$(($(stat -c %s "$det") / 1000000))
echo "input: $det ($mb MB), $(nproc) cores, load average: $(load_average)"
cat "$det" >/dev/null # warm the page cache so every run sees the same conditions
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() { # label, command...
  local label=$1
  shift
  /usr/bin/time -v "$@" 2>"$out/time.txt" >/dev/null || { cat "$out/time.txt"; exit 1; }
  awk -v l="$label" -v w="$(wall_seconds "$out/time.txt")" -v mb="$mb" -v rss="$(peak_rss_kb "$out/time.txt")" \
    -v cpu="$(cpu_seconds "$out/time.txt")" \
    'BEGIN { printf "%-38s %7.2f s wall  %7.2f s CPU  %7.0f MB/s  %6.0f MB peak RSS\n", l, w, cpu, mb / w, rss / 1024 }'
}
measure "baseline: cat > /dev/null" cat "$det"
for preset in centerpoint cbmot-count cbmot-score scoretrack; do
  measure "track --config $preset" "$bin" -q track --detections "$det" --frames "$data/frames_meta.json" \
    --config "$root/configs/$preset.json" --output "$out/tracks.json"
done
measure "track --config cbmot-fusion --fuse CAM" "$bin" -q track --detections "$det" \
  --frames "$data/frames_meta.json" --config "$root/configs/cbmot-fusion.json" --fuse "$data/camera_tracks.json" \
  --output "$out/tracks.json"
measure "track --config cbmot-score (tables)" "$bin" -q track --detections "$det" --dataroot "$data" \
  --version v1.0-trainval --split val --config "$root/configs/cbmot-score.json" --output "$out/tracks.json"
if [[ ${BASELINE_PYTHON:-0} == 1 ]]; then
  measure "baseline: python3 json.load" python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$det"
fi
