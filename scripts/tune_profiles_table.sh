#!/usr/bin/env bash
# `scoretrack tune` against the simulator's detector profiles: for each profile, a tuning set and a
# held-aside val-scale set of another seed are simulated (kept in WORK), the scoretrack preset is tuned
# on the first, and the preset, the tuned config and cbmot-score are tracked and evaluated on the second.
# Prints one Markdown table per profile (scripts/tracker_table.sh) and the tune's line. Sets and tuned
# configs already in WORK are reused.
# Usage: scripts/tune_profiles_table.sh WORK [MINUTES [PROFILE...]]
#   (defaults: 10 minutes; centerpoint noisy thresholded camera; tuning set 150 scenes of seed 11,
#   held-aside set 150 scenes of seed 7; TUNE_SCENES / TEST_SCENES / TUNE_SEED / TEST_SEED override;
#   SEARCHES="coordinate bobyqa sbplx" tunes once with each `tune --search` and adds a row for each)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCORETRACK_BIN:-$root/build/scoretrack}
work=$1
minutes=${2:-10}
shift $(($# >= 2 ? 2 : $#))
profiles=("$@")
((${#profiles[@]})) || profiles=(centerpoint noisy thresholded camera)
mkdir -p "$work"
sim() {  # dir seed scenes profile
  [[ -f $1/detections.json ]] || "$bin" -q simulate --out "$1" --seed "$2" --scenes "$3" --boxes-per-sample 500 \
    --split val --detector "$4"
}
for p in "${profiles[@]}"; do
  sim "$work/tune-$p" "${TUNE_SEED:-11}" "${TUNE_SCENES:-150}" "$p"
  sim "$work/test-$p" "${TEST_SEED:-7}" "${TEST_SCENES:-150}" "$p"
  rows=()
  for search in ${SEARCHES:-coordinate}; do
    # The coordinate search's config keeps the name it had before --search existed.
    name=tuned-$p
    [[ $search == coordinate ]] || name=tuned-$p-$search
    [[ -f $work/$name.json ]] || "$bin" -q tune --detections "$work/tune-$p/detections.json" --dataroot "$work/tune-$p" --split val \
      --minutes "$minutes" --search "$search" --out "$work/$name.json" --report "$work/report-$p-$search"
    label=tuned
    [[ -z ${SEARCHES:-} ]] || label="tuned ($search)"
    rows+=("$label=$work/$name.json")
  done
  echo "### profile $p (tuned ${minutes} min on seed ${TUNE_SEED:-11}, ${TUNE_SCENES:-150} scenes; held-aside seed ${TEST_SEED:-7}, ${TEST_SCENES:-150} scenes)"
  for r in "${rows[@]}"; do
    python3 -c "import json,sys; t=json.load(open(sys.argv[2]))['tuned']; print('%s, tuning data: AMOTA %.3f -> %.3f, %d configs in %.1f min' % (sys.argv[1], t['before']['overall'], t['after']['overall'], t['evaluations'], t['search_minutes']))" "${r%%=*}" "${r#*=}"
  done
  SCORETRACK_BIN=$bin "$root/scripts/tracker_table.sh" "$work/test-$p" scoretrack "${rows[@]}" cbmot-score
  echo
done
