#!/usr/bin/env bash
# The learned score update against `mul` on a held-aside simulated set (docs/learned_update.md,
# "Measurements"): simulates a training set (seed 101) and a test set (seed 202), writes the training pairs
# (cbmot-count, as CBMOT's Results.sh line 1), trains the isotonic table and scoretrack's network, converts
# CBMOT-trained models if given, then tracks the test set with each update in the point tracker (with and
# without the late fusion) and the Kalman tracker and prints a Markdown table of the devkit metrics.
#
# Usage: scripts/learned_update_table.sh WORK_DIR [LABEL=CBMOT_MODEL.pth ...]
#   WORK_DIR   keeps the sets, the pairs and the models (reused when present: delete a file to redo it)
#   LABEL=FILE a model saved by CBMOT's lsuf_train.py (torch.save) trained on WORK_DIR/train/pairs.json,
#              converted with scripts/convert_torch_score_model.py (needs python3-torch); LABEL names its rows
# Environment: SCORETRACK_BIN (default build/scoretrack), EPOCHS (scoretrack's network: the default 1051;
#   a space-separated list trains one model per count), SCENES (30), PYTHON (/usr/bin/python3).
#
# CBMOT's training (not run here: 4 to 40 s an epoch on the shared two cores) is its own script, unchanged but
# for the input path, the epoch count and the epochs saved, e.g. (from the root of a CBMOT checkout):
#   sed -e "s|'../work_dir1/train_data_2input.json'|'WORK_DIR/train/pairs.json'|" -e "s/iterations = 1300/iterations = 1051/" \
#     -e "s/if e == 1050:/if e in (299, 1050):/" learning_score_update_function/lsuf_train.py >train.py
#   /usr/bin/python3 train.py   # writes hl4_LeakyReLU_hu100_e299_2i.pth and ..._e1050_2i.pth
# then: scripts/learned_update_table.sh WORK_DIR "300 epochs=CBMOT/hl4_LeakyReLU_hu100_e299_2i.pth"
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK_BIN:-$root/build/scoretrack}
python=${PYTHON:-/usr/bin/python3}
epochs_list=${EPOCHS:-1051}
scenes=${SCENES:-30}
work=${1:?usage: scripts/learned_update_table.sh WORK_DIR [LABEL=CBMOT_MODEL.pth ...]}
shift
mkdir -p "$work"
work=$(cd "$work" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
log() { echo "learned_update_table: $*" >&2; }

[[ -f $work/train/detections.json ]] ||
  "$bin" -q simulate --out "$work/train" --scenes "$scenes" --seed 101 --boxes-per-sample 200
[[ -f $work/test/detections.json ]] ||
  "$bin" -q simulate --out "$work/test" --scenes "$scenes" --seed 202 --boxes-per-sample 200 --camera-tracks
[[ -f $work/train/pairs.json ]] ||
  "$bin" -q track --detections "$work/train/detections.json" --dataroot "$work/train" --split val \
    --config cbmot-count --output "$work/train/tracks.json" --write-training-pairs "$work/train/pairs.json"

# The models: label=file, in the table's order.
models=()
[[ -f $work/isotonic.json ]] ||
  "$bin" -q learn-update --pairs "$work/train/pairs.json" --out "$work/isotonic.json" --method isotonic
for e in $epochs_list; do
  m=$work/network_e$e.json
  if [[ ! -f $m ]]; then
    log "training scoretrack's network, $e epochs"
    /usr/bin/time -f "learned_update_table: learn-update --epochs $e: %U s user, %e s wall" \
      "$bin" -q learn-update --pairs "$work/train/pairs.json" --out "$m" --epochs "$e" --seed 0
  fi
  models+=("ours, $e epochs=$m")
done
for arg in "$@"; do
  label=${arg%%=*} pth=${arg#*=}
  m=$work/cbmot_$(basename "$pth" .pth).json
  [[ -f $m ]] || "$python" "$root/scripts/convert_torch_score_model.py" "$pth" "$m" >&2
  models+=("CBMOT's lsuf_train.py, $label=$m")
done
models+=("isotonic table=$work/isotonic.json")

db=(--dataroot "$work/test")
row() {  # tracker config-label update-label track-flags...
  local tracker=$1 config=$2 update=$3
  shift 3
  "$bin" -q track --detections "$work/test/detections.json" --frames "$work/test/frames_meta.json" \
    --output "$tmp/t.json" "$@"
  "$bin" -q eval --results "$tmp/t.json" "${db[@]}" --output-dir "$tmp/eval" >/dev/null
  "$python" - "$tmp/eval/metrics_summary.json" "$tracker" "$config" "$update" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cells = sys.argv[2:5] + ["%.3f" % d[k] for k in ("amota", "amotp", "mota")] + [str(int(d["ids"]))]
print("| " + " | ".join(cells) + " |", flush=True)
PY
}
block() {  # tracker config-label track-flags...: mul, then every model
  local tracker=$1 config=$2
  shift 2
  row "$tracker" "$config" "mul" "$@"
  for entry in "${models[@]}"; do
    row "$tracker" "$config" "learned: ${entry%%=*}" "$@" --score-update learned --score-model "${entry#*=}"
  done
}

echo "| tracker | config | score update | AMOTA | AMOTP | MOTA | IDS |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
block point "cbmot-score (decay 0.2, max_age 40)" --config cbmot-score
block point "cbmot-score --decay 0 --max-age 6" --config cbmot-score --decay 0 --max-age 6
row "point + fusion" "cbmot-fusion (decay 0.2, max_age 40)" "mul" --config cbmot-fusion \
  --fuse "$work/test/camera_tracks.json"
row "point + fusion" "cbmot-fusion --decay 0 --max-age 6" "mul" --config cbmot-fusion --decay 0 --max-age 6 \
  --fuse "$work/test/camera_tracks.json"
for entry in "${models[@]}"; do
  row "point + fusion" "cbmot-learned-fusion (decay 0, max_age 6)" "learned: ${entry%%=*}" \
    --config cbmot-learned-fusion --score-model "${entry#*=}" --fuse "$work/test/camera_tracks.json"
done
block Kalman "configs/scoretrack.json (decay 0.15)" --config "$root/configs/scoretrack.json"
