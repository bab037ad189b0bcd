#!/usr/bin/env bash
# Benchmarks `scoretrack persist`: one frame of 50 detections against maps of 1,000 to 100,000 stored objects
# (target: at most 1 ms at 1,000), with the hash-grid neighbour search and, in the same run, a linear scan
# as the baseline. Then times the whole command on the simulated OIS scenes.
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_build bench_persist
echo "== association of one frame (Google Benchmark; Time = wall, CPU = this thread), load average: $(load_average)"
"$build_dir/bench_persist" --benchmark_repetitions="${REPETITIONS:-5}" --benchmark_report_aggregates_only=true \
  --benchmark_min_time="${MIN_TIME:-0.2}"
echo
echo "== whole command on the simulated OIS scenes (scoretrack simulate --ois; persist --output --eval)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" -q simulate --ois --out "$work" --seed 1
/usr/bin/time -f "persist: %e s wall, %M KB peak RSS" "$bin" -q persist \
  --input "$work/ois_frames.json" --output "$work/map.json" --eval "$work/ois_ground_truth.json" >/dev/null
