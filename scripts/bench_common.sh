# Shared by the scripts/bench_*.sh benchmarks (sourced, not run): installs what is missing, builds the
# Release binary in build-bench/, provides the cached val-scale data set and parses /usr/bin/time -v.
#   BUILD_DIR=...            build folder (default build-bench/)
#   SCORETRACK=path          use an existing binary instead of building one
#   SCORETRACK_BENCH_DATA=   val-scale data folder (default /tmp/scoretrack-bench-val, generated once)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# bench_build [TARGET...]: sets $bin to the scoretrack binary; build output is shown only on failure.
bench_build() {
  "$root/scripts/install_deps.sh"
  local build=${BUILD_DIR:-$root/build-bench}
  if [[ -z ${SCORETRACK:-} || $# -gt 0 ]]; then
    local log
    log=$(mktemp)
    if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_TESTS=OFF \
      -DSCORETRACK_BUILD_BENCH=ON && cmake --build "$build" -j"${JOBS:-$(nproc)}" --target scoretrack "$@"; } \
      >"$log" 2>&1; then
      cat "$log" >&2
      rm -f "$log"
      exit 1
    fi
    rm -f "$log"
  fi
  bin=${SCORETRACK:-$build/scoretrack}
  build_dir=$build
}

# bench_sweep_build: for the sweep benchmarks, JOBS is sweep --jobs ($sweep_jobs), not the build's
# parallelism; then bench_build.
bench_sweep_build() {
  sweep_jobs=${JOBS:-}
  unset JOBS
  bench_build
}

# bench_data [DIR]: sets $data to a folder holding val-scale simulated data (150 scenes x 40 samples x
# 500 boxes: tables, detections.json, frames_meta.json), generating it once if it is not there.
bench_data() {
  data=${1:-${SCORETRACK_BENCH_DATA:-/tmp/scoretrack-bench-val}}
  if [[ ! -f $data/detections.json || ! -d $data/v1.0-trainval ]]; then
    echo "generating val-scale data in $data ..."
    mkdir -p "$data"
    /usr/bin/time -f "simulate: %e s wall, %M KB peak RSS" \
      "$bin" -q simulate --out "$data" --scenes 150 --seed 1 --boxes-per-sample 500 --split val
  fi
}

# bench_camera_tracks: makes sure $data/camera_tracks.json exists (the simulated camera tracker for the
# same world: the same simulate command with --camera-tracks, whose other files are byte-identical).
bench_camera_tracks() {
  if [[ ! -f $data/camera_tracks.json ]]; then
    echo "generating val-scale camera tracks in $data ..."
    local tmp
    tmp=$(mktemp -d "$data/.camera.XXXXXX")
    "$bin" -q simulate --out "$tmp" --scenes 150 --seed 1 --boxes-per-sample 500 --split val --camera-tracks
    mv "$tmp/camera_tracks.json" "$data/camera_tracks.json"
    rm -rf "$tmp"
  fi
}

# Fields of a /usr/bin/time -v report.
wall_seconds() {
  grep "Elapsed (wall clock)" "$1" | awk '{print $NF}' |
    awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }'
}
cpu_seconds() { awk -F': ' '/User time|System time/ { s += $2 } END { print s }' "$1"; }
peak_rss_kb() { awk -F': ' '/Maximum resident set size/ { print $2 }' "$1"; }
load_average() { cut -d' ' -f1-3 /proc/loadavg; }

# bench_data_cbmot_shaped [DIR]: sets $data to a val-scale set shaped like CenterPoint's val output as
# CBMOT reads it (150 scenes x 40 samples, 211 boxes per sample), generating it once.
bench_data_cbmot_shaped() {
  data=${1:-${SCORETRACK_BENCH_DATA211:-/tmp/scoretrack-bench-val211}}
  if [[ ! -f $data/detections.json || ! -d $data/v1.0-trainval ]]; then
    echo "generating the 211-box val-scale set in $data ..."
    mkdir -p "$data"
    "$bin" -q simulate --out "$data" --scenes 150 --seed 1 --boxes-per-sample 211 --split val
  fi
}
