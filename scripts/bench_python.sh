#!/usr/bin/env bash
# Benchmark of the Python drop-in against the CLI: the devkit-style script of tests/python (TrackingEval +
# config_factory imported from scoretrack) and `scoretrack eval` on the same val-scale submission, run
# alternately; prints each run's wall seconds and peak RSS, the medians and the drop-in's overhead.
# Usage: scripts/bench_python.sh [RUNS]   (default 3 runs of each)
#   SCORETRACK_BENCH_DATA=DIR  the val-scale set (default /tmp/scoretrack-bench-val; generated once with
#                              `scoretrack simulate --scenes 150 --seed 1 --boxes-per-sample 500`)
#   PYTHON=...                 interpreter (default /usr/bin/python3, Debian's)
#   BUILD_DIR=...              build tree with the module (default build-bench-py/, configured Release if new)
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
runs=${1:-3}
PYTHON=${PYTHON:-/usr/bin/python3}
"$root/scripts/install_deps.sh"
build=${BUILD_DIR:-$root/build-bench-py}
log=$(mktemp)
# A tree that is already configured (e.g. BUILD_DIR=build-py of scripts/test.sh) is only brought up to date.
configure=(cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_TESTS=OFF
  -DSCORETRACK_BUILD_BENCH=OFF -DSCORETRACK_PYTHON=ON "-DPython_EXECUTABLE=$PYTHON")
[[ -f $build/CMakeCache.txt ]] && configure=(true)
if ! { "${configure[@]}" && cmake --build "$build" -j"${JOBS:-$(nproc)}" --target scoretrack _scoretrack; } \
  >"$log" 2>&1; then
  cat "$log" >&2
  exit 1
fi
rm -f "$log"
bin=$build/scoretrack
bench_data
results=$data/tracks-centerpoint.json
if [[ ! -f $results ]]; then
  echo "tracking the simulated detections (centerpoint preset) ..."
  "$bin" -q track --detections "$data/detections.json" --frames "$data/frames_meta.json" \
    --config centerpoint --output "$results"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The devkit script with the import swap, exactly as the drop-in test runs it.
sed -e '/^from nuscenes.eval.common.config import config_factory$/d' \
  -e 's/^from nuscenes.eval.tracking.evaluate import TrackingEval$/from scoretrack import TrackingEval, config_factory/' \
  "$root/tests/python/devkit_eval_script.py" >"$out/script.py"
echo "results: $results ($(($(stat -c %s "$results") / 1000000)) MB), $(nproc) cores, load average: $(load_average)"
cat "$results" "$data/v1.0-trainval"/*.json >/dev/null # warm the page cache
cli_times=() py_times=() cli_cpu=() py_cpu=()
for ((i = 1; i <= runs; i++)); do
  /usr/bin/time -v "$bin" -q eval --results "$results" --dataroot "$data" --split val \
    --output-dir "$out/cli" >/dev/null 2>"$out/time.txt" || { cat "$out/time.txt"; exit 1; }
  cli_times+=("$(wall_seconds "$out/time.txt")")
  cli_cpu+=("$(cpu_seconds "$out/time.txt")")
  printf "run %d  CLI     eval: %6.2f s wall, %6.2f s CPU, %5.0f MB peak RSS\n" "$i" "${cli_times[-1]}" \
    "${cli_cpu[-1]}" "$(($(peak_rss_kb "$out/time.txt") / 1024))"
  PYTHONPATH=$build/python /usr/bin/time -v "$PYTHON" "$out/script.py" "$results" "$out/py" "$data" \
    >/dev/null 2>"$out/time.txt" || { cat "$out/time.txt"; exit 1; }
  py_times+=("$(wall_seconds "$out/time.txt")")
  py_cpu+=("$(cpu_seconds "$out/time.txt")")
  printf "run %d  drop-in eval: %6.2f s wall, %6.2f s CPU, %5.0f MB peak RSS\n" "$i" "${py_times[-1]}" \
    "${py_cpu[-1]}" "$(($(peak_rss_kb "$out/time.txt") / 1024))"
done
# Same numbers from both (the run time aside).
cmp <(grep -v '"eval_time"' "$out/cli/metrics_summary.json") <(grep -v '"eval_time"' "$out/py/metrics_summary.json")
median() { printf "%s\n" "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
c=$(median "${cli_times[@]}") p=$(median "${py_times[@]}")
cc=$(median "${cli_cpu[@]}") pc=$(median "${py_cpu[@]}")
awk -v c="$c" -v p="$p" -v cc="$cc" -v pc="$pc" -v n="$runs" 'BEGIN {
  printf "median of %d: CLI %.2f s wall / %.2f s CPU, drop-in %.2f s wall / %.2f s CPU: the binding adds %+.1f %% wall, %+.1f %% CPU (target < 10 %%); metrics_summary.json identical\n",
    n, c, cc, p, pc, 100 * (p - c) / c, 100 * (pc - cc) / cc }'
