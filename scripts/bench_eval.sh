#!/usr/bin/env bash
# Benchmark of `scoretrack eval` on a val-scale set (150 scenes x 40 samples), tables loading included.
# Usage: scripts/bench_eval.sh [DATAROOT [VERSION [RESULTS]]]
#   DATAROOT  a folder written by `scoretrack simulate` (default: the cached val-scale set, see
#             bench_common.sh)
#   VERSION   database version folder (default v1.0-trainval)
#   RESULTS   tracking submission to evaluate (default: `scoretrack track --config centerpoint` on the
#             simulated detections, cached next to them as tracks-centerpoint.json)
# Prints wall seconds, CPU seconds and peak RSS of the whole command: with the tables read (--no-cache,
# both motmetrics rules), then with a fresh ground-truth cache (tables read, entry written) and a second
# submission (cbmot-score tracks) served from that cache. Targets: <= 10 s, <= 1 GB at val scale (with
# --extra-metrics (HOTA, IDF1) at most +50 %); on the `simulate --trainval` database <= 15 s, <= 2 GB,
# and <= 3 s from the cache.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_build
version=${2:-v1.0-trainval}
if [[ -n ${1:-} && -d $1/$version ]]; then data=$1; else bench_data "${1:-}"; fi
results=${3:-}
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
echo "results: $results ($(($(stat -c %s "$results") / 1000000)) MB), $(nproc) cores, load average: $(load_average)"
cat "$results" "$data/$version"/*.json >/dev/null # warm the page cache
# The devkit metrics under both motmetrics rules, then the same with TrackEval's HOTA and IDF1 added.
for run in "1.4" "1.1" "1.4 --extra-metrics"; do
  read -r compat extra <<<"$run"
  /usr/bin/time -v "$bin" eval --results "$results" --dataroot "$data" --version "$version" --split val \
    --output-dir "$out/metrics" --motmetrics-compat "$compat" --no-cache ${extra:+"$extra"} >"$out/table.txt" 2>"$out/time.txt" ||
    { cat "$out/time.txt"; exit 1; }
  amota=$(grep "^AMOTA" "$out/table.txt" | cut -f2)
  hota=$(awk -F'\t' '$1 ~ /^mean/ { print " HOTA " $2 " IDF1 " $10 }' "$out/table.txt")
  awk -v c="$run" -v w="$(wall_seconds "$out/time.txt")" -v cpu="$(cpu_seconds "$out/time.txt")" \
    -v rss="$(peak_rss_kb "$out/time.txt")" -v a="$amota" -v h="$hota" \
    'BEGIN { printf "eval --motmetrics-compat %s: %6.2f s wall, %6.2f s CPU, %6.0f MB peak RSS (AMOTA %s%s)\n", c, w, cpu, rss / 1024, a, h }'
done
second=$data/tracks-cbmot-score.json
if [[ ! -f $second ]]; then
  echo "tracking the simulated detections (cbmot-score preset) ..."
  "$bin" -q track --detections "$data/detections.json" --frames "$data/frames_meta.json" \
    --config "$root/configs/cbmot-score.json" --output "$second"
fi
for run in "cold cache:$results" "warm cache, another submission:$second"; do
  /usr/bin/time -v "$bin" eval --results "${run#*:}" --dataroot "$data" --version "$version" --split val \
    --output-dir "$out/metrics" --cache-dir "$out/cache" >"$out/table.txt" 2>"$out/time.txt" ||
    { cat "$out/time.txt"; exit 1; }
  awk -v c="${run%%:*}" -v w="$(wall_seconds "$out/time.txt")" -v cpu="$(cpu_seconds "$out/time.txt")" \
    -v rss="$(peak_rss_kb "$out/time.txt")" -v a="$(grep "^AMOTA" "$out/table.txt" | cut -f2)" \
    'BEGIN { printf "eval, %s: %6.2f s wall, %6.2f s CPU, %6.0f MB peak RSS (AMOTA %s)\n", c, w, cpu, rss / 1024, a }'
done
