#!/usr/bin/env bash
# Runs the README's GNU parallel sweep: 4 shards of a data_samples grid as 4 processes under
# `parallel -j 4`; `sweep merge` of the shards must equal a single-process run of the same grid row for
# row. Installs Debian's parallel if it is missing.
#   SCORETRACK=path   binary under test (default build/scoretrack)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${SCORETRACK:-$root/build/scoretrack}")
[[ -x $bin ]] || { echo "test_parallel: no binary at $bin (set SCORETRACK)" >&2; exit 1; }
source "$root/scripts/sweep_test_common.sh"
if [[ $(id -u) -eq 0 ]]; then "$root/scripts/install_deps.sh" parallel; fi
command -v parallel >/dev/null || { echo "test_parallel: GNU parallel is not installed" >&2; exit 1; }

work=$(mktemp -d /tmp/scoretrack-parallel.XXXXXX)
trap 'rm -rf "$work"' EXIT
make_grid "$work/grid.json"
cd "$work"
parallel --will-cite --halt now,fail=1 -j 4 "$bin" -q sweep --detections "$samples/detections.json" \
  --dataroot "$samples" --split val --config cbmot-score --grid-file grid.json --jobs 1 \
  --shard {}/4 --out sweep/shard-{} ">" sweep-{}.log ::: 0 1 2 3
"$bin" -q sweep merge sweep/shard-* --out sweep/all >/dev/null
"$bin" -q sweep --detections "$samples/detections.json" --dataroot "$samples" --split val \
  --config cbmot-score --grid-file grid.json --jobs 2 --out single >/dev/null
compare_sweeps sweep/all single test_parallel
