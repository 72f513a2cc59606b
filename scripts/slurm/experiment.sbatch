#!/bin/bash
# One shard of a sharded amloc experiment or study per task of a Slurm job array:
# task K of an array of N runs `AMLOC AMLOC_ARGS… --threads C --shard K/N --out
# OUT_ROOT/shard_K` (C: the task's --cpus-per-task), so AMLOC_ARGS give none of
# these three.
#
#   sbatch --array=0-$((N-1)) --export=ALL,AMLOC_SHARDS=N \
#     scripts/slurm/experiment.sbatch OUT_ROOT AMLOC AMLOC_ARGS…
#
# N comes from AMLOC_SHARDS (else the array's task count), so a failed or requeued
# task can be rerun alone with `--array=K` and the same AMLOC_SHARDS; a shard whose
# outputs are complete does nothing. scripts/slurm/submit.sh submits the array and
# the merge job that waits for it.
#SBATCH --job-name=amloc-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=amloc-shard-%A_%a.out
set -euo pipefail
if (($# < 2)) || [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "usage: sbatch --array=0-(N-1) $0 OUT_ROOT AMLOC AMLOC_ARGS..." >&2
  exit 2
fi
out_root=$1
shift
shards=${AMLOC_SHARDS:-$SLURM_ARRAY_TASK_COUNT}
exec "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --out "$out_root/shard_$SLURM_ARRAY_TASK_ID"
