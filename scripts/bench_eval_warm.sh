#!/usr/bin/env bash
# `eval` from a warm ground-truth cache on the full-size database (`simulate --trainval`, val: 150 scenes),
# this build against a baseline binary (e.g. the previous commit's) alternately, RUNS times each, first
# on the otherwise idle machine and then with one CPU-bound process beside it. Prints every run's wall
# and CPU seconds and peak RSS, and the medians (target: at most 3 s wall with the process beside).
# Usage: scripts/bench_eval_warm.sh DATAROOT RESULTS [RUNS]      (default 5 runs)
#   BASELINE=path   the binary to compare with (default: none, this build alone)
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
[[ $# -ge 2 ]] || { echo "usage: $0 DATAROOT RESULTS [RUNS]" >&2; exit 2; }
data=$1 results=$2 runs=${3:-5}
bench_build
work=$(mktemp -d)
trap 'rm -rf "$work"; [[ -n ${beside:-} ]] && kill "$beside" 2>/dev/null || true' EXIT
bins=("$bin")
[[ -n ${BASELINE:-} ]] && bins+=("$BASELINE")
echo "results: $results ($(($(stat -c %s "$results") / 1000000)) MB), $(nproc) cores, load average: $(load_average)"
cat "$results" >/dev/null
"$bin" -q eval --results "$results" --dataroot "$data" --split val --output-dir "$work/out" \
  --cache-dir "$work/cache" >/dev/null # the cache entry (tables read once)
median() { printf "%s\n" $1 | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for mode in idle beside; do
  if [[ $mode == beside ]]; then
    (while :; do :; done) &
    beside=$!
  fi
  declare -A walls=()
  for ((r = 1; r <= runs; r++)); do
    for b in "${bins[@]}"; do
      /usr/bin/time -v -o "$work/time.txt" "$b" -q eval --results "$results" --dataroot "$data" --split val \
        --output-dir "$work/out" --cache-dir "$work/cache" >/dev/null 2>&1 || { cat "$work/time.txt"; exit 1; }
      w=$(wall_seconds "$work/time.txt")
      walls[$b]+="$w "
      printf "%-6s %-40s %5.2f s wall %5.2f s CPU %4.0f MB peak RSS\n" "$mode" "$b" "$w" \
        "$(cpu_seconds "$work/time.txt")" "$(($(peak_rss_kb "$work/time.txt") / 1024))"
    done
  done
  for b in "${bins[@]}"; do printf "%-6s median of %d, %s: %.2f s wall\n" "$mode" "$runs" "$b" "$(median "${walls[$b]}")"; done
done
