#!/bin/bash
# Submits a sharded amloc experiment or study to Slurm: a job array of N shards
# (experiment.sbatch) and a merge job that runs once every shard succeeded,
# writing the outputs of one unsharded run into OUT_DIR (the shards go to
# OUT_DIR/shards/shard_K). Prints the two job ids. The commands that take
# --shard: experiment active-sensing|active-navigation and study
# active-sensing|resolutions|kidnap.
#
#   scripts/slurm/submit.sh N OUT_DIR AMLOC AMLOC_ARGS…
#   e.g. scripts/slurm/submit.sh 8 results/sensing build/cli/amloc \
#          experiment active-sensing --map maps/corridor.yaml --runs 48
#        scripts/slurm/submit.sh 3 results/grids build/cli/amloc \
#          study resolutions --map M.yaml --log L --xy-res 0.4,0.2,0.1 --angles 72
#
# Extra sbatch options (partition, time, account) go in SBATCH_OPTIONS.
set -euo pipefail
if (($# < 4)); then
  echo "usage: $0 N OUT_DIR AMLOC AMLOC_ARGS..." >&2
  exit 2
fi
n=$1 out=$2 amloc=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
read -r -a extra <<< "${SBATCH_OPTIONS:-}"
mkdir -p "$out/shards"
array=$(sbatch --parsable "${extra[@]}" --array="0-$((n - 1))" --export="ALL,AMLOC_SHARDS=$n" \
  --output="$out/shards/slurm-%A_%a.out" "$here/experiment.sbatch" "$out/shards" "$amloc" "$@")
array=${array%%;*}  # "id;cluster" on a federation
dirs=()
for ((k = 0; k < n; ++k)); do dirs+=("$out/shards/shard_$k"); done
merge=$(sbatch --parsable "${extra[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --job-name=amloc-merge --output="$out/slurm-merge-%j.out" \
  --wrap="$(printf '%q ' "$amloc" merge --out "$out" "${dirs[@]}")")
echo "shards: job array $array; merge: job ${merge%%;*}"
