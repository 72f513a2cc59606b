#!/usr/bin/env bash
# SIGTERM (or SIGINT) in the middle of `amloc localize` over a log file: the log is
# fed through a named pipe that stays open, so the run is surely mid-log when the
# signal comes. amloc must exit non-zero within seconds, leaving the poses streamed
# so far and a summary marked "complete": false, "stopped": "interrupted".
#   signal_test.sh TERM|INT AMLOC MAP LOG_GZ WORK_DIR
set -u
sig=$1 amloc=$2 map=$3 log=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1
fail() {
  echo "FAIL: $*"; cat loc.err 2>/dev/null
  kill -9 "${loc:-}" "${feeder:-}" 2>/dev/null; exit 1
}

mkfifo log.fifo
"$amloc" localize --map "$map" --log log.fifo --sensor laser --beams 24 --xy-res 0.4 --angles 36 \
  --poses poses.csv --summary summary.json --quiet >loc.out 2>loc.err &
loc=$!
# Held open read-write (which does not block): the run never sees the end of the log.
exec 3<>log.fifo
gzip -dc "$log" | head -n 700 >&3 &  # about 25 scans, complete lines
feeder=$!
for _ in $(seq 600); do
  [ -f poses.csv ] && [ "$(wc -l <poses.csv)" -ge 6 ] && break
  sleep 0.1
done
[ "$(wc -l <poses.csv 2>/dev/null || echo 0)" -ge 6 ] || fail "no poses streamed"
kill -"$sig" $loc
start=$(date +%s)
for _ in $(seq 300); do kill -0 $loc 2>/dev/null || break; sleep 0.1; done
kill -0 $loc 2>/dev/null && fail "still running 30 s after SIG$sig"
wait $loc; rc=$?
kill "$feeder" 2>/dev/null
exec 3>&-
elapsed=$(( $(date +%s) - start ))
[ $rc -ne 0 ] || fail "exit status 0 after SIG$sig"
[ $rc -lt 128 ] || fail "killed by a signal ($rc) instead of finishing its outputs"
rows=$(( $(wc -l <poses.csv) - 1 ))
python3 - "$rows" <<'PY' || fail "summary check"
import json, sys
s = json.load(open("summary.json"))
assert s["complete"] is False, s
assert s["stopped"] == "interrupted", s["stopped"]
assert s["steps"] == int(sys.argv[1]), (s["steps"], sys.argv[1])
PY
grep -q "interrupted" loc.err || fail "no message about the interruption"
echo "SIG$sig: exit $rc after ${elapsed} s, $rows poses kept, summary marked incomplete"
