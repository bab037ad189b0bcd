#!/usr/bin/env bash
# Benchmark of `scoretrack simulate` at val scale (150 scenes x 40 samples, 500 boxes per sample):
# Release build in build-bench/, run under /usr/bin/time -v, prints wall time, MB written, MB/s, peak RSS.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build-bench}
out=$(mktemp -d "${TMPDIR:-/tmp}/scoretrack-bench-sim.XXXXXX")
trap 'rm -rf "$out"' EXIT
# Build output only on failure.
if ! { cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_TESTS=OFF &&
  cmake --build "$build_dir" -j"${JOBS:-2}" --target scoretrack; } >"$out/build.log" 2>&1; then
  cat "$out/build.log" >&2
  exit 1
fi
log="$out/time.log"
/usr/bin/time -v "$build_dir/scoretrack" -q simulate --out "$out/data" --scenes 150 --seed 1 --boxes-per-sample 500 \
  2>"$log"
wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$log" |
  awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }')
rss_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$log")
bytes=$(du -sb "$out/data" | cut -f1)
awk -v w="$wall" -v b="$bytes" -v r="$rss_kb" 'BEGIN {
  printf "simulate val scale: wall %.2f s, written %.1f MB, %.1f MB/s, peak RSS %.1f MB\n", w, b / 1e6, b / 1e6 / w, r / 1024 }'
