#!/bin/bash
# An adaptive localization resumed from a checkpoint on its coarse level, and from
# one on its tiles, ends with the poses and summary of an uninterrupted run (all
# but the timings and tiles_cast, which counts the tables a resume casts again).
# A memory limit of 0.05 GiB puts the coarse level at 0.2 m x 36 angles under the
# 0.1 m x 72 grid, and the belief moves to the tiles at update 2.
#
#   check_resume_adaptive.sh AMLOC MAP LOG_GZ WORK_DIR
set -euo pipefail
amloc=$1 map=$2 log_gz=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
gzip -dc "$log_gz" > "$work/run.log"
common=(localize --map "$map" --log "$work/run.log" --sensor laser --xy-res 0.1 --angles 72
        --threads 2 --quiet)
run=("${common[@]}" --memory-limit-gb 0.05 --representation adaptive)
"$amloc" "${run[@]}" --poses "$work/reference.csv" --summary "$work/reference.json"
outputs=(--poses "$work/poses.csv" --summary "$work/summary.json"
         --checkpoint "$work/ckpt.json" --checkpoint-every 1)
ignored='"(model_s|per_update_ms|total_s|peak_rss_mb|tiles_cast)"'
for case in "1 false" "2 true"; do
  read -r steps tiled <<< "$case"
  "$amloc" "${run[@]}" "${outputs[@]}" --max-steps "$steps"
  grep -q "\"tiled\": $tiled" "$work/ckpt.json" ||
    { echo "the checkpoint of update $steps is not tiled: $tiled"; exit 1; }
  "$amloc" "${run[@]}" "${outputs[@]}" --resume "$work/ckpt.json"
  cmp "$work/reference.csv" "$work/poses.csv"
  diff <(grep -vE "$ignored" "$work/reference.json") <(grep -vE "$ignored" "$work/summary.json")
  echo "resumed from update $steps (tiled: $tiled): the same poses and summary"
done
# Only the last checkpoint's arrays are kept.
arrays=$(ls "$work" | grep -c '^ckpt\..*\.npy$')
[ "$arrays" -eq 2 ] || { echo "$arrays checkpoint arrays left, expected 2"; exit 1; }
# A dense run does not resume an adaptive run's checkpoint.
"$amloc" "${run[@]}" --max-steps 2 --checkpoint "$work/ckpt.json" --checkpoint-every 1
if "$amloc" "${common[@]}" --representation dense --resume "$work/ckpt.json" \
  2> "$work/refused.txt"; then
  echo "a dense run resumed an adaptive checkpoint"; exit 1
fi
grep -q -- 'representation: this run has "dense", the checkpoint was taken with "adaptive"' \
  "$work/refused.txt"
echo "refused: a dense run resuming the adaptive checkpoint"
