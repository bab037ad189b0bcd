#!/usr/bin/env bash
# Benchmarks `scoretrack persist`: one frame of 50 detections against maps of 1,000 to 100,000 stored objects
# (target: at most 1 ms at 1,000), with the hash-grid neighbour search and, in the same run, a linear scan
# as the baseline. Then times the whole command on the simulated OIS scenes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build-bench}
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_BENCH=ON >/dev/null
cmake --build "$build_dir" -j"${JOBS:-$(nproc)}" --target bench_persist scoretrack

echo "== association of one frame (Google Benchmark; Time = wall, CPU = this thread)"
"$build_dir/bench_persist" --benchmark_repetitions="${REPETITIONS:-5}" --benchmark_report_aggregates_only=true \
  --benchmark_min_time="${MIN_TIME:-0.2}"

echo
echo "== whole command on the simulated OIS scenes (scoretrack simulate --ois; persist --output --eval)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if "$build_dir/scoretrack" simulate --ois --out "$work" --seed 1 >/dev/null 2>&1; then
  /usr/bin/time -f "persist: %e s wall, %M KB peak RSS" "$build_dir/scoretrack" -q persist \
    --input "$work/ois_frames.json" --output "$work/map.json" --eval "$work/ois_ground_truth.json" >/dev/null
else
  echo "(scoretrack simulate --ois is not wired yet: skipped)"
fi
