#!/bin/sh
# A Slurm job array that renders frames 0 to 14999 (10 minutes at 25 fps)
# of the Solar System at 4K in 64 shards:
#
#   sbatch --array=1-64 scripts/farm/slurm.sbatch
#
# Each array task runs task.sh, which turns SLURM_ARRAY_TASK_ID into its
# --shard. A task that was cut off at its time limit is simply submitted
# again (sbatch --array=17 ...): frames already written are skipped.
#SBATCH --job-name=render-frame
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=render-%A_%a.log
set -eu
SCENE=${SCENE:-scenes/solar_system.xml}
OUT=${OUT:-out/frame-%05d.png}
FIRST=${FIRST:-0}
LAST=${LAST:-14999}
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-64}}
exec sh "$(dirname "$0")/task.sh" "$SCENE" "$OUT" "$FIRST" "$LAST" "$SHARDS" \
    --size "${SIZE:-3840x2160}" --threads "${SLURM_CPUS_PER_TASK:-4}"
