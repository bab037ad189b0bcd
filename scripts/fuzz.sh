#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) and runs each for SECONDS (default 30):
# first the saved crash inputs of fuzz/regressions/TARGET (each must now run cleanly), then fuzzing
# from the committed seed corpus fuzz/corpus/TARGET. New corpus entries go to build-fuzz/corpus/TARGET,
# crash inputs to build-fuzz/artifacts/. Prints executions and coverage per target; fails on a crash.
#   scripts/fuzz.sh [SECONDS]     FUZZ_PARALLEL=N runs N targets at once (default 2); FUZZ_TARGETS="a b"
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
build_dir=${FUZZ_BUILD_DIR:-$root/build-fuzz}
parallel=${FUZZ_PARALLEL:-2}
CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DSCORETRACK_FUZZ=ON -DSCORETRACK_BUILD_TESTS=OFF \
  -DSCORETRACK_BUILD_BENCH=OFF >/dev/null
targets=${FUZZ_TARGETS:-$(cd "$root/fuzz" && ls ./fuzz_*.cpp | sed 's|^\./fuzz_||; s|\.cpp$||')}
cmake --build "$build_dir" -j"${JOBS:-$(nproc)}" --target $(printf 'fuzz_%s ' $targets)

run_target() {
  local t=$1 bin="$build_dir/fuzz/fuzz_$1" log="$build_dir/logs/$1.log"
  mkdir -p "$build_dir/corpus/$t" "$build_dir/artifacts/$t" "$build_dir/logs"
  if compgen -G "$root/fuzz/regressions/$t/*" >/dev/null; then
    if ! "$bin" -runs=1 "$root"/fuzz/regressions/"$t"/* >"$log.regressions" 2>&1; then
      echo "$t: a saved crash input fails again (log: $log.regressions)"
      return 1
    fi
  fi
  if ! "$bin" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix="$build_dir/artifacts/$t/" "$build_dir/corpus/$t" "$root/fuzz/corpus/$t" >"$log" 2>&1; then
    echo "$t: CRASH (log: $log, input in $build_dir/artifacts/$t/)"
    grep -m3 -E "ERROR|runtime error|terminate|uncaught" "$log" || true
    return 1
  fi
  local last execs
  last=$(grep -E "^#[0-9]+" "$log" | tail -1)
  execs=$(grep -m1 "stat::number_of_executed_units" "$log" | awk '{print $2}')
  printf '%-24s %10s execs  %s\n' "$t" "$execs" "$(grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' <<<"$last")"
}
export -f run_target
export root build_dir seconds
# shellcheck disable=SC2086
printf '%s\n' $targets | xargs -P "$parallel" -I{} bash -c 'run_target {}'
