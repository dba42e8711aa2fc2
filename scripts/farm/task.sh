#!/bin/sh
# task.sh: one task of a render farm: the shard of the frames that this
# task's index names, under any scheduler (doc/farm.md).
#
#   task.sh SCENE PATTERN FIRST LAST SHARDS [render-frame options...]
#
# The task's index comes from the scheduler: SLURM_ARRAY_TASK_ID (Slurm job
# arrays, from --array's first index), JOB_COMPLETION_INDEX (Kubernetes
# Indexed Jobs, from 0), PARALLEL_SEQ (GNU parallel, from 1), or TASK_INDEX
# (from 1) for anything else. Frames already written are skipped, so a task
# that was killed can simply be run again; its manifest goes beside the
# frames. Set RENDER_FRAME to the program (default: render-frame on PATH,
# or the one beside this script's repository build).
set -eu
[ $# -ge 5 ] || { echo "usage: task.sh SCENE PATTERN FIRST LAST SHARDS [render-frame options...]" >&2; exit 2; }
scene=$1 pattern=$2 first=$3 last=$4 shards=$5
shift 5
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
elif [ -n "${JOB_COMPLETION_INDEX:-}" ]; then
    k=$((JOB_COMPLETION_INDEX + 1))
elif [ -n "${PARALLEL_SEQ:-}" ]; then
    k=$PARALLEL_SEQ
elif [ -n "${TASK_INDEX:-}" ]; then
    k=$TASK_INDEX
else
    echo "task.sh: no task index (SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, PARALLEL_SEQ or TASK_INDEX)" >&2
    exit 2
fi
rf=${RENDER_FRAME:-render-frame}
dir=$(dirname "$pattern")
exec "$rf" "$scene" --start "$first" --end "$last" --shard "$k/$shards" --skip-existing \
    --manifest "$dir/manifest-$k-of-$shards.tsv" -o "$pattern" -q "$@"
