#!/usr/bin/env bash
# Benchmark of `scoretrack eval` on a val-scale set (150 scenes x 40 samples), tables loading included.
# Usage: scripts/bench_eval.sh [DATAROOT [VERSION [RESULTS]]]
#   DATAROOT  a folder written by `scoretrack simulate` (default: generated once and cached in
#             $SCORETRACK_BENCH_DATA or /tmp/scoretrack-bench-val)
#   VERSION   database version folder (default v1.0-trainval)
#   RESULTS   tracking submission to evaluate (default: `scoretrack track --config centerpoint` on the
#             simulated detections, cached next to them as tracks-centerpoint.json)
# Prints wall seconds, CPU seconds and peak RSS of the whole command. Targets: <= 10 s, <= 1 GB.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
build=${BUILD_DIR:-$root/build-bench}
BUILD_DIR=$build BUILD_TYPE=Release "$root/scripts/build.sh" -DSCORETRACK_BUILD_TESTS=OFF -DSCORETRACK_BUILD_BENCH=OFF >/dev/null
bin=$build/scoretrack
data=${1:-${SCORETRACK_BENCH_DATA:-/tmp/scoretrack-bench-val}}
version=${2:-v1.0-trainval}
results=${3:-}
if [[ ! -d $data/$version ]]; then
  echo "generating val-scale data in $data ..."
  mkdir -p "$data"
  "$bin" -q simulate --out "$data" --scenes 150 --seed 1 --boxes-per-sample 500 --split val --version "$version"
fi
if [[ -z $results ]]; then
  results=$data/tracks-centerpoint.json
  if [[ ! -f $results ]]; then
    echo "tracking the simulated detections (centerpoint preset) ..."
    "$bin" -q track --detections "$data/detections.json" --frames "$data/frames_meta.json" \
      --config "$root/configs/centerpoint.json" --output "$results"
  fi
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "results: $results ($(( $(stat -c %s "$results") / 1000000 )) MB), $(nproc) cores," \
  "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cat "$results" "$data/$version"/*.json > /dev/null  # warm the page cache
for compat in 1.4 1.1; do
  /usr/bin/time -v "$bin" eval --results "$results" --dataroot "$data" --version "$version" --split val \
    --output-dir "$out/metrics" --motmetrics-compat "$compat" > "$out/table.txt" 2> "$out/time.txt" ||
    { cat "$out/time.txt"; exit 1; }
  wall=$(grep "Elapsed (wall clock)" "$out/time.txt" | awk '{print $NF}' |
    awk -F: '{ if (NF==3) print $1*3600+$2*60+$3; else print $1*60+$2 }')
  user=$(grep "User time" "$out/time.txt" | awk '{print $NF}')
  sys=$(grep "System time" "$out/time.txt" | awk '{print $NF}')
  rss=$(grep "Maximum resident set size" "$out/time.txt" | awk '{print $NF}')
  amota=$(grep "^AMOTA" "$out/table.txt" | cut -f2)
  awk -v c="$compat" -v w="$wall" -v u="$user" -v s="$sys" -v rss="$rss" -v a="$amota" \
    'BEGIN { printf "eval --motmetrics-compat %s: %6.2f s wall, %6.2f s CPU, %6.0f MB peak RSS (AMOTA %s)\n", c, w, u + s, rss / 1024, a }'
done
