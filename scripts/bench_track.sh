#!/usr/bin/env bash
# Benchmark of `scoretrack track` on a val-scale detection file (150 scenes x 40 samples x 500 boxes,
# about 1.3 GB), generated once by `scoretrack simulate` and cached. Prints wall seconds, input MB/s and
# peak RSS of the whole command for each preset, next to the same-run baseline of reading the file once
# (`cat > /dev/null`, the I/O floor). Usage: scripts/bench_track.sh [DATA_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
build=${BUILD_DIR:-$root/build-bench}
BUILD_DIR=$build BUILD_TYPE=Release "$root/scripts/build.sh" -DSCORETRACK_BUILD_TESTS=OFF -DSCORETRACK_BUILD_BENCH=OFF >/dev/null
bin=$build/scoretrack
data=${1:-${SCORETRACK_BENCH_DATA:-/tmp/scoretrack-bench-val}}
if [[ ! -f $data/detections.json ]]; then
  echo "generating val-scale data in $data ..."
  mkdir -p "$data"
  /usr/bin/time -f "simulate: %e s wall, %M KB peak RSS" \
    "$bin" -q simulate --out "$data" --scenes 150 --seed 1 --boxes-per-sample 500 --split val
fi
det=$data/detections.json
mb=$(( $(stat -c %s "$det") / 1000000 ))
echo "input: $det ($mb MB), $(nproc) cores, load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cat "$det" > /dev/null  # warm the page cache so every run sees the same conditions
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() {  # label, command...
  local label=$1; shift
  /usr/bin/time -v "$@" 2> "$out/time.txt" > /dev/null || { cat "$out/time.txt"; exit 1; }
  local wall rss
  wall=$(grep "Elapsed (wall clock)" "$out/time.txt" | awk '{print $NF}' | awk -F: '{ if (NF==3) print $1*3600+$2*60+$3; else print $1*60+$2 }')
  rss=$(grep "Maximum resident set size" "$out/time.txt" | awk '{print $NF}')
  awk -v l="$label" -v w="$wall" -v mb="$mb" -v rss="$rss" \
    'BEGIN { printf "%-38s %7.2f s  %7.0f MB/s  %6.0f MB peak RSS\n", l, w, mb / w, rss / 1024 }'
}
measure "baseline: cat > /dev/null" cat "$det"
for preset in centerpoint cbmot-count cbmot-score; do
  measure "track --config $preset" "$bin" -q track --detections "$det" --frames "$data/frames_meta.json" \
    --config "$root/configs/$preset.json" --output "$out/tracks.json"
done
measure "track --config cbmot-score (tables)" "$bin" -q track --detections "$det" --dataroot "$data" \
  --version v1.0-trainval --split val --config "$root/configs/cbmot-score.json" --output "$out/tracks.json"
if [[ ${BASELINE_PYTHON:-0} == 1 ]]; then
  measure "baseline: python3 json.load" python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$det"
fi
