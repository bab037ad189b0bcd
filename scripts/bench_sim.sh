#!/usr/bin/env bash
# Benchmark of `scoretrack simulate` at val scale (150 scenes x 40 samples, 500 boxes per sample), into a
# fresh temporary folder: wall time, MB written, MB/s, peak RSS. Target: at most 60 s.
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
