# Shared by scripts/test_slurm.sh and scripts/test_parallel.sh (sourced, not run): the test grid on
# data_samples and the check that merged shards equal a single-process sweep.
samples=$root/data_samples

# wait_for SECONDS CMD...: retries CMD every 0.2 s until it succeeds; fails after SECONDS.
wait_for() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.2
  done
}

# free_port [EXCLUDE]: a TCP port on 127.0.0.1 that nothing listens on.
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 40000))
    [[ $p == "${1:-}" ]] && continue
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
  done
}

# make_grid FILE: 3 x 2 x 2 = 12 configurations, so 4 shards get 3 each.
make_grid() {
  cat >"$1" <<'JSON'
{"decay": "0.1:0.3:0.1", "score_update": ["mul", "max"], "activation": [0, 0.2]}
JSON
}

# compare_sweeps MERGED SINGLE NAME: same rows (12), same files, byte for byte.
compare_sweeps() {
  local merged=$1 single=$2 name=$3 f rows
  for f in results.csv results.jsonl best.json; do
    if ! cmp -s "$merged/$f" "$single/$f"; then
      echo "$name: FAIL: merged $f differs from the single-process sweep" >&2
      diff "$merged/$f" "$single/$f" | head -n 20 >&2
      exit 1
    fi
  done
  rows=$(($(wc -l <"$single/results.csv") - 1))
  if ((rows != 12)); then
    echo "$name: FAIL: $rows rows, expected the 12 configurations of the grid" >&2
    exit 1
  fi
  echo "$name: OK: 4 shards merged = single-process sweep, $rows rows identical"
}
