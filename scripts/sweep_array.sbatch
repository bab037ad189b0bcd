#!/bin/bash
# A sweep as a Slurm job array, one shard per array task:
#   sbatch --array=0-31 scripts/sweep_array.sbatch DETECTIONS DATAROOT GRID_FILE OUT [CONFIG] [SPLIT]
# writes OUT/shard-<task>; afterwards `scoretrack sweep merge OUT/shard-* --out OUT/all`. The array must
# start at 0 with step 1 (the task count is the shard count). SCORETRACK names the binary (default:
# scoretrack on PATH). The #SBATCH lines are defaults; sbatch options on the command line win.
#SBATCH --job-name=scoretrack-sweep
#SBATCH --array=0-31
#SBATCH --cpus-per-task=4
#SBATCH --mem=6G
#SBATCH --time=02:00:00
set -euo pipefail
if (($# < 4)); then
  echo "usage: sbatch --array=0-N $0 DETECTIONS DATAROOT GRID_FILE OUT [CONFIG] [SPLIT]" >&2
  exit 2
fi
detections=$1 dataroot=$2 grid=$3 out=$4 config=${5:-cbmot-score} split=${6:-val}
mem=()
# The node's limit for this task (MB), so that sweep sizes itself to what Slurm granted.
if [[ -n ${SLURM_MEM_PER_NODE:-} ]]; then mem=(--mem "${SLURM_MEM_PER_NODE}M"); fi
exec "${SCORETRACK:-scoretrack}" sweep --detections "$detections" --dataroot "$dataroot" --split "$split" \
  --config "$config" --grid-file "$grid" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${mem[@]}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$out/shard-$SLURM_ARRAY_TASK_ID"
