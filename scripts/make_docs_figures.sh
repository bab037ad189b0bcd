#!/usr/bin/env bash
# Regenerates every picture and results table the docs show, from shipped data (docs/ci.md, "Docs that
# cannot go stale").
# Usage: scripts/make_docs_figures.sh [--check] [--full]
#   (none)   writes the pictures (docs/img/), their sources' hashes (docs/img/SOURCES.sha256), the tables
#            made from data_samples/ and ci/baseline/
#   --check  writes nothing: fails (exit 1) when a committed table or ci/baseline/ differs from what the
#            current binary gives, or when a picture's sources (the data it is drawn from, the command, the
#            plotting script) hash differently from SOURCES.sha256. What CI runs.
#   --full   also the tables of the val-scale simulated sets (seeds 7 and 8; minutes, several GB in
#            FULL_DIR, default /tmp/scoretrack-docs-full; kept for reruns). Not part of --check.
# SCORETRACK_BIN names the binary (default build/scoretrack). The pictures need matplotlib
# (scripts/install_deps.sh; the interpreter rule of scripts/render_curves.py).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK_BIN:-$root/build/scoretrack}
check=0 full=0
for a in "$@"; do
  case $a in
    --check) check=1 ;;
    --full) full=1 ;;
    *) echo "usage: scripts/make_docs_figures.sh [--check] [--full]" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "make_docs_figures: $bin not found (build it, or set SCORETRACK_BIN)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root"
samples=(--dataroot data_samples --version v1.0-trainval --split val)
st() { "$bin" -q "$@" 2>/dev/null; }
failures=0
stale() { echo "make_docs_figures: STALE: $*" >&2; failures=$((failures + 1)); }

# sources NAME CMD FILE...: the hash line of one picture: the command and every file it is drawn from.
declare -a source_lines=()
sources() {
  local name=$1 cmd=$2
  shift 2
  source_lines+=("$( { printf '%s\n' "$cmd"; sha256sum "$@" | cut -d' ' -f1; } | sha256sum | cut -d' ' -f1)  $name")
}

# table NAME FILE CONTENT_FILE: the Markdown table between <!-- table:NAME --> and <!-- /table --> in FILE.
table() {
  python3 - "$@" "$check" <<'PY' || failures=$((failures + 1))
import re, sys
name, path, content_path, check = sys.argv[1:5]
text = open(path, encoding="utf-8").read()
new = open(content_path, encoding="utf-8").read().rstrip("\n")
pat = re.compile(r"(<!-- table:%s -->\n)(.*?)(\n<!-- /table -->)" % re.escape(name), re.S)
m = pat.search(text)
if not m:
    sys.exit(f"make_docs_figures: {path}: no <!-- table:{name} --> ... <!-- /table --> markers")
if m.group(2) == new:
    sys.exit(0)
if check == "1":
    print(f"make_docs_figures: STALE: table {name} in {path} differs from what the binary gives now:\n{new}",
          file=sys.stderr)
    sys.exit(1)
open(path, "w", encoding="utf-8").write(text[:m.start(2)] + new + text[m.end(2):])
print(f"make_docs_figures: table {name} in {path} updated")
PY
}

# 1. cbmot-score on data_samples, as the regression gate of docs/ci.md runs it: ci/baseline/.
st track --detections data_samples/detections.json --frames data_samples/frames_meta.json \
  --config configs/cbmot-score.json --output "$work/tracks.json"
st eval --results "$work/tracks.json" "${samples[@]}" --output-dir "$work/eval" --per-scene --extra-metrics >/dev/null
for f in metrics_summary.json metrics_per_scene.json; do
  if ((check)); then
    # eval_time is the run's duration: the one field that differs between two runs.
    python3 - "$work/eval/$f" "ci/baseline/$f" <<'PY' || stale "ci/baseline/$f differs from the current cbmot-score on data_samples"
import json, sys
def load(p):
    d = json.load(open(p))
    d.pop("eval_time", None)
    return d
sys.exit(0 if load(sys.argv[1]) == load(sys.argv[2]) else 1)
PY
  else
    mkdir -p ci/baseline && cp "$work/eval/$f" "ci/baseline/$f"
  fi
done

# 2. The devkit's curves (docs/eval.md): MOTA against recall, drawn from metrics_details.json.
cmd_curves="eval --render-curves (cbmot-score, data_samples) -> mota.png"
sources docs/img/curves_mota.png "$cmd_curves" "$work/eval/metrics_details.json" scripts/render_curves.py
# 3. Scene pictures (docs/eval.md, docs/diagnostics.md): scene-0014, cars, frame 20 and the summary.
cmd_scene="render --scene scene-0014 --class car --frames 20:21 (cbmot-score, data_samples)"
st render --results "$work/tracks.json" "${samples[@]}" --scene scene-0014 --class car --frames 20:21 \
  --out "$work/scene" >/dev/null
sources docs/img/scene_frame.png "$cmd_scene frame" "$work/scene/events_scene-0014.json" scripts/render_scene.py
sources docs/img/scene_summary.png "$cmd_scene summary" "$work/scene/events_scene-0014.json" scripts/render_scene.py
# 4. The sweep plot (docs/sweep.md): AMOTA against decay, one line per update function.
grid=(--grid decay=0:0.4:0.05 --grid score_update=mul,parallel,add,max)
st sweep --detections data_samples/detections.json "${samples[@]}" --config cbmot-score "${grid[@]}" \
  --jobs 2 --out "$work/sweep" >/dev/null
cmd_sweep="sweep --config cbmot-score ${grid[*]}; plot_sweep.py --x decay --by score_update"
sources docs/img/sweep_amota_decay.png "$cmd_sweep" "$work/sweep/results.csv" scripts/plot_sweep.py

if ((check)); then
  printf '%s\n' "${source_lines[@]}" >"$work/SOURCES.sha256"
  if ! diff -u docs/img/SOURCES.sha256 "$work/SOURCES.sha256" >&2; then
    stale "pictures whose sources changed (lines above; run scripts/make_docs_figures.sh and commit docs/img/)"
  fi
else
  st eval --results "$work/tracks.json" "${samples[@]}" --output-dir "$work/eval2" --render-curves "$work/curves" >/dev/null
  cp "$work/curves/mota.png" docs/img/curves_mota.png
  cp "$work/scene/scene-0014_020.png" docs/img/scene_frame.png
  cp "$work/scene/scene-0014_summary.png" docs/img/scene_summary.png
  "$(dirname "$0")/plot_sweep.py" "$work/sweep" --x decay --by score_update --metric amota >/dev/null
  cp "$work/sweep/amota_decay_by_score_update.png" docs/img/sweep_amota_decay.png
  printf '%s\n' "${source_lines[@]}" >docs/img/SOURCES.sha256
fi

# 5. The presets on the shipped samples (docs/track.md).
SCORETRACK_BIN=$bin scripts/tracker_table.sh data_samples centerpoint cbmot-count cbmot-score cbmot-fusion \
  scoretrack=configs/scoretrack.json scoretrack-fusion 2>/dev/null >"$work/presets.md"
table presets-data-samples docs/track.md "$work/presets.md"

# 6. --full: the val-scale tables (README, docs/tracker.md, docs/fuse.md).
if ((full)); then
  full_dir=${FULL_DIR:-/tmp/scoretrack-docs-full}
  for seed in 7 8; do
    d=$full_dir/seed$seed
    if [[ ! -f $d/camera_tracks.json ]]; then
      "$bin" -q simulate --out "$d" --scenes 150 --seed "$seed" --boxes-per-sample 500 --split val --camera-tracks
    fi
  done
  SCORETRACK_BIN=$bin RECALL=1 scripts/tracker_table.sh "$full_dir/seed7" centerpoint cbmot-count cbmot-score \
    scoretrack=configs/scoretrack.json >"$work/seed7.md"
  table trackers-seed7 README.md "$work/seed7.md"
  table trackers-seed7 docs/tracker.md "$work/seed7.md"
  SCORETRACK_BIN=$bin scripts/tracker_table.sh "$full_dir/seed8" centerpoint cbmot-count cbmot-score \
    scoretrack=configs/scoretrack.json >"$work/seed8.md"
  table trackers-seed8 docs/tracker.md "$work/seed8.md"
  SCORETRACK_BIN=$bin scripts/fusion_table.sh "$full_dir/seed7" >"$work/fusion.md"
  table fusion-seed7 docs/fuse.md "$work/fusion.md"
fi

if ((failures)); then
  echo "make_docs_figures: $failures stale figure(s) or table(s); regenerate with scripts/make_docs_figures.sh" >&2
  exit 1
fi
echo "make_docs_figures: $( ((check)) && echo "every figure and table is current" || echo "done")"
