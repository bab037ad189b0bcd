#!/usr/bin/env bash
# `track` against CBMOT's main() on a val-scale file shaped like CenterPoint's val output (150 scenes x 40
# samples x 211 boxes: `simulate --scenes 150 --seed 1 --boxes-per-sample 211 --split val`, generated once),
# all in one run: CBMOT's main() with `--score_update multiplication --score_decay 0.2` (Results.sh line 3,
# = cbmot-score; scripts/cbmot_main_timing.py times the main() call alone), the floor (simdjson's own parse
# of the input plus writing the output's bytes: bench_parse_write_floor), then `track` with cbmot-score
# and scoretrack on all cores and with --threads 1, RUNS times each, alternately. Prints wall, CPU and peak
# RSS per run and the medians as multiples of CBMOT's time and of the floor (targets: 1/150 of CBMOT,
# 2x the floor, 300 MB).
# Usage: scripts/bench_track_vs_cbmot.sh [RUNS]        (default 3)
#   CBMOT_DIR=DIR      a checkout of cogsys-tuebingen/CBMOT (a bare git directory is exported); required
#   CBMOT_SECONDS=S    skip running CBMOT and use S seconds (from an earlier run of this script)
#   BESIDE=1           keep one CPU-bound process running beside the measurements (a loaded machine)
#   SCORETRACK=BIN FLOOR=BIN  use these binaries (scoretrack, bench_parse_write_floor) instead of building
set -euo pipefail
source "$(dirname "$0")/bench_common.sh"
runs=${1:-3}
if [[ -n ${SCORETRACK:-} && -n ${FLOOR:-} ]]; then bench_build; else bench_build bench_parse_write_floor; fi
floor_bin=${FLOOR:-$build_dir/bench_parse_write_floor}
bench_data_cbmot_shaped
det=$data/detections.json
work=$(mktemp -d)
trap 'rm -rf "$work"; [[ -n ${beside:-} ]] && kill "$beside" 2>/dev/null || true' EXIT
if [[ ${BESIDE:-0} == 1 ]]; then
  (while :; do :; done) &
  beside=$!
fi
echo "input: $det ($(($(stat -c %s "$det") / 1000000)) MB), $(nproc) cores, load average: $(load_average)," \
  "beside: ${BESIDE:-0}"
cat "$det" >/dev/null # the page cache, for every run alike

if [[ -n ${CBMOT_SECONDS:-} ]]; then
  cbmot=$CBMOT_SECONDS
  echo "CBMOT main(): $cbmot s (CBMOT_SECONDS)"
else
  [[ -n ${CBMOT_DIR:-} ]] || { echo "set CBMOT_DIR to a checkout of cogsys-tuebingen/CBMOT" >&2; exit 2; }
  src=$CBMOT_DIR
  if [[ ! -f $src/main.py ]]; then # a bare git directory
    src=$work/cbmot
    mkdir -p "$src"
    git --git-dir="$CBMOT_DIR" archive HEAD | tar -x -C "$src"
  fi
  /usr/bin/time -v -o "$work/cbmot-time.txt" /usr/bin/python3 "$root/scripts/cbmot_main_timing.py" "$src" "$det" \
    "$data/frames_meta.json" "$work/cbmot-work" --score_update multiplication --score_decay 0.2 \
    >"$work/cbmot.log"
  cbmot=$(sed -n 's/^CBMOT main(): \([0-9.]*\) s wall$/\1/p' "$work/cbmot.log")
  printf "CBMOT main(): %.2f s wall (the process: %.2f s wall, %.0f MB peak RSS)\n" "$cbmot" \
    "$(wall_seconds "$work/cbmot-time.txt")" "$(($(peak_rss_kb "$work/cbmot-time.txt") / 1024))"
  rm -rf "$work/cbmot-work"
fi

declare -A walls
measure() { # label, command...
  local label=$1
  shift
  /usr/bin/time -v -o "$work/time.txt" "$@" >/dev/null 2>&1 || { cat "$work/time.txt"; exit 1; }
  local w
  w=$(wall_seconds "$work/time.txt")
  walls[$label]+="$w "
  printf "%-34s %6.2f s wall %6.2f s CPU %5.0f MB peak RSS\n" "$label" "$w" "$(cpu_seconds "$work/time.txt")" \
    "$(($(peak_rss_kb "$work/time.txt") / 1024))"
}
out_bytes=0
for ((r = 1; r <= runs; r++)); do
  for preset in cbmot-score scoretrack; do
    for threads in 0 1; do
      measure "track $preset --threads $threads" "$bin" -q track --detections "$det" \
        --frames "$data/frames_meta.json" --config "$root/configs/$preset.json" --threads "$threads" --output "$work/tracks.json"
      out_bytes=$(stat -c %s "$work/tracks.json")
    done
  done
  "$floor_bin" "$det" "$out_bytes" "$work/floor.json" | tee "$work/floor.txt"
  walls[floor]+="$(sed -n 's/.*total \([0-9.]*\) s.*/\1/p' "$work/floor.txt") "
  rm -f "$work/floor.json" "$work/tracks.json"
done
median() { printf "%s\n" $1 | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
floor=$(median "${walls[floor]}")
echo
echo "medians of $runs runs (floor: simdjson's parse + writing the output's bytes, $floor s):"
for label in "track cbmot-score --threads 0" "track cbmot-score --threads 1" "track scoretrack --threads 0" \
  "track scoretrack --threads 1"; do
  m=$(median "${walls[$label]}")
  awk -v l="$label" -v m="$m" -v c="$cbmot" -v f="$floor" \
    'BEGIN { printf "%-34s %6.2f s: %5.0fx CBMOT (target 150x), %.2fx the floor (target 2x)\n", l, m, c / m, m / f }'
done
