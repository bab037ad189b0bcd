#!/usr/bin/env bash
# Configurations per second of `scoretrack sweep` at val scale for the point tracker and the Kalman
# tracker, in one run: 9 configurations each (decay x activation around the preset's own point) of
# cbmot-score and of scoretrack on the 211-box val-scale set (bench_common.sh: bench_data_cbmot_shaped),
# detections and ground truth loaded once per sweep. Prints each sweep's configurations per second, the
# tracking CPU seconds per configuration (as sweep reports them) and the Kalman tracker's cost as a
# multiple of the point tracker's (target: at most 1.5x).
# Usage: scripts/bench_sweep_trackers.sh [DATA_DIR]     JOBS=N: sweep --jobs (default: hardware threads)
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
bench_sweep_build
bench_data_cbmot_shaped "${1:-}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "== sweep: 9 configurations per tracker on $data, $(nproc) cores, load average: $(load_average)"
run() { # label, config, grid...
  local label=$1 config=$2
  shift 2
  "$bin" sweep --detections "$data/detections.json" --dataroot "$data" --version v1.0-trainval --split val \
    --config "$config" "$@" ${sweep_jobs:+--jobs "$sweep_jobs"} --out "$work/$label" >"$work/$label.log" 2>&1 ||
    { cat "$work/$label.log"; exit 1; }
  # "N configurations in W s wall, P s per configuration; per configuration and job: tracking T s wall / C s CPU, ..."
  sed -n 's/.*sweep: \([0-9]*\) configurations in \([0-9.]*\) s wall.*tracking \([0-9.]*\) s wall \/ \([0-9.]*\) s CPU, evaluation \([0-9.]*\) s wall \/ \([0-9.]*\) s CPU.*/\1 \2 \3 \4 \5 \6/p' \
    "$work/$label.log" >"$work/$label.txt"
  read -r n wall track_wall track_cpu eval_wall eval_cpu <"$work/$label.txt"
  awk -v l="$label" -v n="$n" -v w="$wall" -v tw="$track_wall" -v tc="$track_cpu" -v ew="$eval_wall" -v ec="$eval_cpu" \
    'BEGIN { printf "%-8s %d configurations in %.1f s: %.3f configurations/s; per configuration and job: tracking %.2f s wall / %.2f s CPU, evaluation %.2f s wall / %.2f s CPU\n", l, n, w, n / w, tw, tc, ew, ec }'
}
run point "$root/configs/cbmot-score.json" --grid decay=0.1,0.2,0.3 --grid activation=0.5,0.8,1
run kalman "$root/configs/scoretrack.json" --grid decay=0.1,0.15,0.2 --grid activation=0.2,0.3,0.4
read -r _ pw ptw ptc _ _ <"$work/point.txt"
read -r _ kw ktw ktc _ _ <"$work/kalman.txt"
awk -v pw="$pw" -v kw="$kw" -v ptc="$ptc" -v ktc="$ktc" \
  'BEGIN { printf "Kalman / point: %.2fx the wall time per configuration, %.2fx the tracking CPU per configuration (target 1.5x)\n", kw / pw, ktc / ptc }'
