#!/usr/bin/env bash
# Installs what is missing, builds Release, tracks data_samples/ with the project's Kalman tracker
# (scoretrack), CBMOT's count-based baseline and score refinement (cbmot-count, cbmot-score) and the Kalman
# tracker fused with the shipped camera tracklets (scoretrack-fusion), evaluates each with the nuScenes
# tracking metrics and prints a summary.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
# Only the CLI: not the benchmarks, the tests or the bash completion (scripts/bench_build.sh times this build).
BUILD_DIR=${BUILD_DIR:-$root/build} BUILD_TYPE=Release TARGETS=scoretrack "$root/scripts/build.sh" \
  -DSCORETRACK_BUILD_TESTS=OFF
bin=${BUILD_DIR:-$root/build}/scoretrack
data=$root/data_samples
out=${DEMO_OUT:-$root/out/demo}
mkdir -p "$out"
db=(--dataroot "$data" --version v1.0-trainval --split val)
presets=(scoretrack cbmot-count cbmot-score scoretrack-fusion)
for preset in "${presets[@]}"; do
  echo "== track + eval with the preset $preset"
  fuse=()
  [[ $preset == *fusion ]] && fuse=(--fuse "$data/camera_tracks.json")
  "$bin" track --detections "$data/detections.json" "${db[@]}" --config "$preset" "${fuse[@]}" \
    --output "$out/tracks-$preset.json"
  "$bin" eval --results "$out/tracks-$preset.json" "${db[@]}" --output-dir "$out/eval-$preset"
done
echo
metric() {  # file key: the top-level number of a metrics_summary.json
  sed -n "s/^  \"$2\": \([-0-9.eE+NaN]*\),\{0,1\}$/\1/p" "$1" | head -1
}
echo "== summary: data_samples/ (see data_samples/README.md)"
printf "%-18s %8s %8s %8s %8s %6s %6s\n" preset AMOTA AMOTP MOTA recall IDS FRAG
for preset in "${presets[@]}"; do
  f=$out/eval-$preset/metrics_summary.json
  printf "%-18s %8.3f %8.3f %8.3f %8.3f %6.0f %6.0f\n" "$preset" "$(metric "$f" amota)" "$(metric "$f" amotp)" \
    "$(metric "$f" mota)" "$(metric "$f" recall)" "$(metric "$f" ids)" "$(metric "$f" frag)"
done
echo "outputs: the tracks in $out/tracks-PRESET.json, the metrics in $out/eval-PRESET/ (metrics_summary.json)"
