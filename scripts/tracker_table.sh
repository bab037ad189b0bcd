#!/usr/bin/env bash
# Tracks and evaluates one simulated (or real) set with several tracker configs and prints a Markdown table:
# AMOTA, MOTA, IDS, FRAG and per-class AMOTA per config (RECALL=1: also recall, after MOTA).
# Usage: scripts/tracker_table.sh DATA_DIR CONFIG... [-- TRACK_ARGS...]
#   DATA_DIR holds detections.json and the v1.0-trainval tables (scoretrack simulate --out DATA_DIR);
#   CONFIG is a preset name, a config file, or LABEL=FILE_OR_PRESET[@--set,k=v,...] (extra --set flags);
#   a config with a fusion stage fuses DATA_DIR/camera_tracks.json (simulate --camera-tracks).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK_BIN:-$root/build/scoretrack}
data=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
classes="bicycle bus car motorcycle pedestrian trailer truck"
recall=${RECALL:-0}
if ((recall)); then printf '| config | AMOTA | MOTA | recall | IDS | FRAG |'; else printf '| config | AMOTA | MOTA | IDS | FRAG |'; fi
for c in $classes; do printf ' %s |' "$c"; done
printf '\n|---|---|---|---|---|%s%s\n' "$( ((recall)) && printf -- '---|')" "$(for c in $classes; do printf -- '---|'; done)"
for spec in "$@"; do
  label=${spec%%=*}
  rest=${spec#*=}
  [[ $spec == *=* ]] || { label=$(basename "$spec" .json); rest=$spec; }
  config=${rest%%@*}
  sets=()
  if [[ $rest == *@* ]]; then
    IFS=',' read -r -a kv <<<"${rest#*@}"
    for s in "${kv[@]}"; do sets+=(--set "$s"); done
  fi
  fuse=()  # a config with a fusion stage gets the set's camera tracklets
  effective=$("$bin" -q track --config "$config" --dump-config)
  if grep -q '^  "fusion"' <<<"$effective"; then
    fuse=(--fuse "$data/camera_tracks.json")
  fi
  "$bin" -q track --detections "$data/detections.json" --dataroot "$data" --version v1.0-trainval --split val \
    --config "$config" "${sets[@]}" "${fuse[@]}" --output "$work/tracks.json"
  "$bin" -q eval --results "$work/tracks.json" --dataroot "$data" --version v1.0-trainval --split val \
    --output-dir "$work/eval" >/dev/null
  python3 - "$work/eval/metrics_summary.json" "$label" "$recall" $classes <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cells = [sys.argv[2], "%.3f" % d["amota"], "%.3f" % d["mota"]]
cells += ["%.3f" % d["recall"]] if sys.argv[3] == "1" else []
cells += [str(int(d["ids"])), str(int(d["frag"]))]
cells += ["%.3f" % d["label_metrics"]["amota"][c] for c in sys.argv[4:]]
print("| " + " | ".join(cells) + " |")
PY
done
