#!/usr/bin/env bash
# Benchmarks `scoretrack sweep`: 100 configurations (decay x score_update x activation on the cbmot-score
# preset) over val-scale simulated data (150 scenes), detections and ground truth loaded once.
# Target: at most 5 minutes for the 100 configurations on a 2-core machine.
#
#   scripts/bench_sweep.sh [DATA_DIR]   # DATA_DIR from `scoretrack simulate`; generated in a temp dir if absent
#   SCORETRACK=path/to/scoretrack       # use an existing binary instead of building build-bench
#   JOBS=N                              # sweep --jobs (default: hardware threads)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ -z "${SCORETRACK:-}" ]]; then
  build_dir=${BUILD_DIR:-$root/build-bench}
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build_dir" -j"$(nproc)" --target scoretrack
  SCORETRACK=$build_dir/scoretrack
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
data=${1:-}
if [[ -z "$data" ]]; then
  data=$work/data
  echo "== simulating val-scale data (150 scenes) into $data"
  /usr/bin/time -f "simulate: %e s" "$SCORETRACK" simulate --out "$data" --scenes 150 --seed 1
fi
ls -l "$data/detections.json"

echo "== sweep: 100 configurations"
log=$work/sweep.log
/usr/bin/time -f "sweep process: %e s wall, %U s user, %M KB peak RSS" \
  "$SCORETRACK" sweep --detections "$data/detections.json" --dataroot "$data" --version v1.0-trainval --split val \
  --config cbmot-score --grid decay=0:0.4:0.1 --grid score_update=mul,parallel,add,max \
  --grid activation=0,0.1,0.2,0.3,0.4 ${JOBS:+--jobs "$JOBS"} --out "$work/sweep" 2>&1 | tee "$log"

echo
echo "== summary"
grep -E "loaded in|configurations in .* wall|peak RSS" "$log" || true
wc -l < "$work/sweep/results.jsonl" | xargs echo "rows in results.jsonl:"
