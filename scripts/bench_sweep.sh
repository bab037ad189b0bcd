#!/usr/bin/env bash
# Benchmarks `scoretrack sweep`: 100 configurations (decay x score_update x activation on the cbmot-score
# preset) over val-scale simulated data (150 scenes), detections and ground truth loaded once.
# Target: at most 5 minutes for the 100 configurations on a 2-core machine.
#   scripts/bench_sweep.sh [DATA_DIR]   # default: the cached val-scale set (bench_common.sh)
#   JOBS=N                              # sweep --jobs (default: hardware threads)
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_sweep_build
bench_data "${1:-}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "== sweep: 100 configurations on $data, $(nproc) cores, load average: $(load_average)"
log=$work/sweep.log
/usr/bin/time -v -o "$work/time.txt" \
  "$bin" sweep --detections "$data/detections.json" --dataroot "$data" --version v1.0-trainval --split val \
  --config cbmot-score --grid decay=0:0.4:0.1 --grid score_update=mul,parallel,add,max \
  --grid activation=0,0.1,0.2,0.3,0.4 ${sweep_jobs:+--jobs "$sweep_jobs"} --out "$work/sweep" 2>&1 | tee "$log"
echo
echo "== summary"
grep -E "loaded in|configurations in .* wall" "$log" || true
awk -v w="$(wall_seconds "$work/time.txt")" -v cpu="$(cpu_seconds "$work/time.txt")" \
  -v rss="$(peak_rss_kb "$work/time.txt")" -v rows="$(wc -l <"$work/sweep/results.jsonl")" \
  'BEGIN { printf "sweep process: %.1f s wall, %.1f s CPU, %.0f MB peak RSS, %d rows in results.jsonl\n", w, cpu, rss / 1024, rows }'
