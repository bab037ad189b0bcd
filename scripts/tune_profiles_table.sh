#!/usr/bin/env bash
# `scoretrack tune` against the simulator's detector profiles: for each profile, a tuning set and a
# held-aside val-scale set of another seed are simulated (kept in WORK), the scoretrack preset is tuned
# on the first, and the preset, the tuned config and cbmot-score are tracked and evaluated on the second.
# Prints one Markdown table per profile (scripts/tracker_table.sh) and the tune's line. Sets and tuned
# configs already in WORK are reused.
# Usage: scripts/tune_profiles_table.sh WORK [MINUTES [PROFILE...]]
#   (defaults: 10 minutes; centerpoint noisy thresholded camera; tuning set 150 scenes of seed 11,
#   held-aside set 150 scenes of seed 7; TUNE_SCENES / TEST_SCENES / TUNE_SEED / TEST_SEED override)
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
  [[ -f $work/tuned-$p.json ]] || "$bin" -q tune --detections "$work/tune-$p/detections.json" --dataroot "$work/tune-$p" --split val \
    --minutes "$minutes" --out "$work/tuned-$p.json" --report "$work/report-$p"
  echo "### profile $p (tuned ${minutes} min on seed ${TUNE_SEED:-11}, ${TUNE_SCENES:-150} scenes; held-aside seed ${TEST_SEED:-7}, ${TEST_SCENES:-150} scenes)"
  python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['tuned']; print('tuning data: AMOTA %.3f -> %.3f, %d configs in %.1f min' % (t['before']['overall'], t['after']['overall'], t['evaluations'], t['search_minutes']))" "$work/tuned-$p.json"
  SCORETRACK_BIN=$bin "$root/scripts/tracker_table.sh" "$work/test-$p" scoretrack "tuned=$work/tuned-$p.json" cbmot-score
  echo
done
