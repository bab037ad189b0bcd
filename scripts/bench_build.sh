#!/usr/bin/env bash
# The first build of scripts/demo.sh, measured: a cold Release build (configure + build, tests off) of the
# targets demo.sh builds, in a scratch directory, ccache off. Prints wall and CPU (user + system) seconds.
# Usage: scripts/bench_build.sh [BASELINE_COMMIT]
#   BASELINE_COMMIT (e.g. 46f28f3): that commit's tree (git archive) is built the same way first, all of its
#   default targets (what its demo.sh built), for a same-run baseline.
# Environment: JOBS (default 2), TARGETS (default: scoretrack, what demo.sh builds), BASELINE_TARGETS
# (default: all), CMAKE_GENERATOR as cmake reads it. Compare the CPU column when the machine is shared.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${JOBS:-2}
export CCACHE_DISABLE=1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scoretrack-bench-build.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

measure() {  # LABEL SOURCE_DIR TARGETS...
  local label=$1 src=$2 b=$tmp/build-$1
  shift 2
  local load0 load1
  load0=$(cut -d' ' -f1-3 /proc/loadavg)
  /usr/bin/time -f "%e %U %S" -o "$tmp/configure-$label" \
    cmake -S "$src" -B "$b" -DCMAKE_BUILD_TYPE=Release -DSCORETRACK_BUILD_TESTS=OFF >/dev/null
  /usr/bin/time -f "%e %U %S" -o "$tmp/build-$label.time" \
    cmake --build "$b" -j"$jobs" --target "$@" >"$tmp/log-$label" 2>&1 || { tail -30 "$tmp/log-$label"; exit 1; }
  load1=$(cut -d' ' -f1-3 /proc/loadavg)
  local cw cu cs bw bu bs
  read -r cw cu cs <"$tmp/configure-$label"
  read -r bw bu bs <"$tmp/build-$label.time"
  printf '%-10s configure + build: wall %6.1f s, CPU %6.1f s (user %.1f + sys %.1f); build alone: wall %.1f s, CPU %.1f s; load average %s -> %s\n' \
    "$label" "$(echo "$cw + $bw" | bc)" "$(echo "$cu + $cs + $bu + $bs" | bc)" "$(echo "$cu + $bu" | bc)" \
    "$(echo "$cs + $bs" | bc)" "$bw" "$(echo "$bu + $bs" | bc)" "$load0" "$load1"
}

echo "cold Release build, -j$jobs, ccache off, $(nproc) cores, $(c++ --version | head -1)"
if (($#)); then
  mkdir -p "$tmp/src-baseline"
  git -C "$root" archive "$1" | tar -x -C "$tmp/src-baseline"
  # shellcheck disable=SC2086
  measure "$(git -C "$root" rev-parse --short "$1")" "$tmp/src-baseline" ${BASELINE_TARGETS:-all}
fi
# shellcheck disable=SC2086
measure this "$root" ${TARGETS:-scoretrack}
