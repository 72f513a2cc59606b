#!/bin/bash
# A localization killed with SIGKILL mid-log and resumed from its last checkpoint
# ends with the poses and summary (all but its timings) of an uninterrupted run.
# The killed run reads its log through a pipe that stalls after 41 scans, so it is
# killed at a known place: right after the checkpoint of update 40.
#
#   check_resume.sh AMLOC MAP LOG_GZ WORK_DIR
set -euo pipefail
amloc=$1 map=$2 log_gz=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
gzip -dc "$log_gz" > "$work/full.log"
# The sensor and format named, so that the pipe is read once.
base=(localize --map "$map" --angles 72 --threads 2 --quiet --log "$work/run.log"
      --sensor laser --format carmen --poses "$work/poses.csv" --summary "$work/summary.json")
run=("${base[@]}" --xy-res 0.2)

cp "$work/full.log" "$work/run.log"
"$amloc" "${run[@]}"
mv "$work/poses.csv" "$work/reference.csv"
mv "$work/summary.json" "$work/reference.json"

rm "$work/run.log"
mkfifo "$work/run.log"
# Without --sensor the pipe would be read twice: refused before it is opened.
if "$amloc" localize --map "$map" --log "$work/run.log" 2> "$work/pipe.txt"; then
  echo "a pipe was accepted with --sensor auto"; exit 1
fi
grep -q -- "--sensor: the log is not a regular file" "$work/pipe.txt"
"$amloc" "${run[@]}" --checkpoint "$work/ckpt.json" --checkpoint-every 10 &
pid=$!
trap 'kill -9 $pid 2>/dev/null || true' EXIT
exec 3>"$work/run.log"
lines=$(grep -n -E '^(FLASER|ROBOTLASER1) ' "$work/full.log" | sed -n 41p | cut -d: -f1)
head -n "$lines" "$work/full.log" >&3
for _ in $(seq 600); do
  grep -q '"step": 40' "$work/ckpt.json" 2>/dev/null && break
  sleep 0.1
done
grep -q '"step": 40' "$work/ckpt.json" || { echo "no checkpoint of update 40"; exit 1; }
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
exec 3>&-
rows=$(($(wc -l < "$work/poses.csv") - 1))
echo "killed after the checkpoint of update 40, the poses CSV holding $rows rows"

rm "$work/run.log"
cp "$work/full.log" "$work/run.log"
"$amloc" "${run[@]}" --checkpoint "$work/ckpt.json" --checkpoint-every 10 --resume "$work/ckpt.json"
cmp "$work/reference.csv" "$work/poses.csv"
timing='"(model_s|per_update_ms|total_s|peak_rss_mb)"'
diff <(grep -vE "$timing" "$work/reference.json") <(grep -vE "$timing" "$work/summary.json")

# Another grid than the checkpoint's is refused, naming the option and both values.
if "$amloc" "${base[@]}" --xy-res 0.25 --resume "$work/ckpt.json" 2> "$work/refused.txt"; then
  echo "a resume with another --xy-res was accepted"; exit 1
fi
grep -q -- "--xy-res: this run has 0.25, the checkpoint was taken with 0.2" "$work/refused.txt"
echo "resumed: the same poses and summary as the uninterrupted run"

# The odometry noise is typed in degrees: 5.7296 deg per metre and 0.0017453 m per
# deg are 0.1 rad per metre and 0.1 m per rad, as the checkpoint records them.
"$amloc" "${run[@]}" --max-steps 1 --checkpoint "$work/noise.json" --checkpoint-every 1 \
  --noise-rot-per-trans 5.729577951308232 --noise-trans-per-rot 0.0017453292519943296
python3 - "$work/noise.json" <<'PY'
import json, sys
noise = json.load(open(sys.argv[1]))["fingerprint"]["noise"]
expected = [0.1, 0.1, 0.1, 0.1]  # rot per rot, rot per trans, trans per trans, trans per rot
assert all(abs(a - b) < 1e-12 for a, b in zip(noise, expected)), noise
print("noise options in degrees recorded in radians:", noise)
PY
