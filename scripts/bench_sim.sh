#!/usr/bin/env bash
# Benchmark of `scoretrack simulate` at val scale (150 scenes x 40 samples, 500 boxes per sample), and of
# `simulate --trainval` (850 scenes, all sensors: ~2.6M sample_data records, ~2.5 GB), into a fresh
# temporary folder: wall time, MB written, MB/s, peak RSS. Target: at most 60 s each. TRAINVAL=0 skips
# the second.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_build
out=$(mktemp -d "${TMPDIR:-/tmp}/scoretrack-bench-sim.XXXXXX")
trap 'rm -rf "$out"' EXIT
echo "$(nproc) cores, load average: $(load_average)"
/usr/bin/time -v -o "$out/time.log" "$bin" -q simulate --out "$out/data" --scenes 150 --seed 1 --boxes-per-sample 500
bytes=$(du -sb "$out/data" | cut -f1)
awk -v w="$(wall_seconds "$out/time.log")" -v b="$bytes" -v r="$(peak_rss_kb "$out/time.log")" 'BEGIN {
  printf "simulate val scale: wall %.2f s, written %.1f MB, %.1f MB/s, peak RSS %.1f MB\n", w, b / 1e6, b / 1e6 / w, r / 1024 }'
if [[ ${TRAINVAL:-1} != 0 ]]; then
  rm -rf "$out/data"
  /usr/bin/time -v -o "$out/time.log" "$bin" -q simulate --trainval --out "$out/data" --seed 1
  bytes=$(du -sb "$out/data" | cut -f1)
  awk -v w="$(wall_seconds "$out/time.log")" -v b="$bytes" -v r="$(peak_rss_kb "$out/time.log")" 'BEGIN {
    printf "simulate --trainval: wall %.2f s, written %.1f MB, %.1f MB/s, peak RSS %.1f MB\n", w, b / 1e6, b / 1e6 / w, r / 1024 }'
fi
