#!/usr/bin/env bash
# Regenerates data_samples/ with the simulator. This is the exact command data_samples/README.md records;
# run it after any change to the world or detector model and commit the result with the golden values.
# Uses $SCORETRACK if set, else builds the scoretrack target (Release) in build-samples/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK:-}
if [[ -z "$bin" ]]; then
  build_dir=${BUILD_DIR:-$root/build-samples}
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_TESTS=OFF \
    -DSCORETRACK_BUILD_BENCH=OFF >/dev/null 2>&1
  cmake --build "$build_dir" -j"${JOBS:-2}" --target scoretrack >/dev/null 2>&1 ||
    cmake --build "$build_dir" --target scoretrack  # repeat to show the errors
  bin=$build_dir/scoretrack
fi
"$bin" simulate --out "$root/data_samples" --scenes 4 --seed 2028 --version v1.0-trainval --split val \
  --samples-per-scene 40 --boxes-per-sample 50 --difficulty nuscenes --camera-tracks
