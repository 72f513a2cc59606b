#!/usr/bin/env bash
# Process-level tests of the live robot link over loopback (127.0.0.1 only).
#   live_link_test.sh converge|kill|sigint|reconnect AMLOC MAPS_DIR WORK_DIR
# converge: a simulated robot in the corridor serves its stream as fast as the
#   localizer reads; `amloc localize --connect` must finish normally, localized.
# kill: the robot is killed (SIGKILL) mid-stream; the localizer must exit non-zero
#   with the poses CSV and a summary marked "complete": false on disk.
# sigint: the localizer gets SIGINT mid-stream; same expectations.
# reconnect: the robot is killed mid-stream and a new one serves on the same port;
#   `--reconnect 20` must carry the run on to a normal end, the gaps counted.
set -u
mode=$1 amloc=$2 maps=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1
fail() { echo "FAIL: $*"; cat sim.err loc.err 2>/dev/null; kill -9 "${sim:-}" 2>/dev/null; exit 1; }

speedup=0 duration=60
[ "$mode" != converge ] && speedup=4 duration=120
"$amloc" simulate --map "$maps/corridor.yaml" --start 9,2.8,180 --controller waypoints \
  --waypoints "6,2.8 6,1.4 19,1.4" --seed 5 --duration $duration --serve 127.0.0.1:0 \
  --port-file port.txt --speedup $speedup --accept-timeout 20 --quiet >sim.out 2>sim.err &
sim=$!
for _ in $(seq 100); do [ -s port.txt ] && break; sleep 0.1; done
[ -s port.txt ] || fail "the simulator did not report its port"
port=$(cat port.txt)

reconnect=()
[ "$mode" = reconnect ] && reconnect=(--reconnect 20)
"$amloc" localize --map "$maps/corridor.yaml" --connect 127.0.0.1:"$port" --sensor sonar \
  --xy-res 0.2 --angles 72 --threads 2 --stall-timeout 5 --poses poses.csv --summary summary.json \
  "${reconnect[@]}" --quiet >loc.out 2>loc.err &
loc=$!

if [ "$mode" = converge ]; then
  wait $loc; rc=$?
  wait $sim; sim_rc=$?
  [ $rc -eq 0 ] || fail "localize exited $rc"
  [ $sim_rc -eq 0 ] || fail "simulate exited $sim_rc"
  python3 - <<'PY' || fail "summary check"
import json
s = json.load(open("summary.json"))
assert s["complete"] is True, s
assert s["steps"] >= 60, s["steps"]
assert s["error_final"]["xy_m"] < 0.5, s["error_final"]
assert s["converged_step"] is not None, s
print("converged at update", s["converged_step"], "of", s["steps"], "final error", s["error_final"])
PY
  exit 0
fi

# Wait for some updates, then cut the run short.
for _ in $(seq 200); do
  [ -f poses.csv ] && [ "$(wc -l <poses.csv)" -ge 6 ] && break
  sleep 0.1
done
[ "$(wc -l <poses.csv 2>/dev/null || echo 0)" -ge 6 ] || fail "no poses streamed"
if [ "$mode" = reconnect ]; then
  kill -9 $sim; wait $sim 2>/dev/null
  sleep 1
  "$amloc" simulate --map "$maps/corridor.yaml" --start 9,2.8,180 --controller waypoints \
    --waypoints "6,2.8 6,1.4 19,1.4" --seed 5 --duration 20 --serve 127.0.0.1:"$port" \
    --speedup 4 --accept-timeout 20 --quiet >sim2.out 2>sim2.err &
  sim=$!
  wait $loc; rc=$?
  wait $sim
  [ $rc -eq 0 ] || fail "localize exited $rc across the reconnection"
  python3 - <<'PY' || fail "reconnect summary check"
import json
s = json.load(open("summary.json"))
assert s["complete"] is True, s
assert s["log"]["reconnects"] >= 1, s["log"]
assert 0 < s["log"]["reconnect_gap_s"] < 20, s["log"]
rows = open("poses.csv").read().splitlines()
assert len(rows) - 1 == s["steps"] and s["steps"] >= 40, (len(rows), s["steps"])
print("reconnected", s["log"]["reconnects"], "times, after", s["log"]["reconnect_gap_s"], "s;", s["steps"], "updates")
PY
  exit 0
elif [ "$mode" = kill ]; then
  kill -9 $sim
else
  kill -INT $loc
fi
start=$(date +%s)
wait $loc; rc=$?
elapsed=$(( $(date +%s) - start ))
kill -9 $sim 2>/dev/null; wait $sim 2>/dev/null
[ $rc -ne 0 ] || fail "localize exited 0 after the run was cut short"
[ $elapsed -le 10 ] || fail "localize took ${elapsed}s to notice"
grep -q "partial outputs written" loc.err || fail "no clear message: $(cat loc.err)"
python3 - "$mode" <<'PY' || fail "partial outputs check"
import json, sys
s = json.load(open("summary.json"))
assert s["complete"] is False, s
rows = open("poses.csv").read().splitlines()
assert len(rows) >= 6 and len(rows) - 1 == s["steps"], (len(rows), s["steps"])
print(sys.argv[1], "->", s["stopped"], "after", s["steps"], "updates")
PY
cat loc.err
exit 0
