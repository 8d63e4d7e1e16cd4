#!/usr/bin/env bash
# The live laser path end to end: `richmap fake-hokuyo` serves a log's scans as a SCIP 2.0
# device on loopback, `richmap serve --laser scip2://...` maps them live (no odometry), and
# the trajectory it holds at the end is scored like the offline one.
#   bench/live_laser.sh LOG RELATIONS [SPEED] [fake-hokuyo fault flags ...]
# SPEED: the log's own pace times this (default 1: a device runs in real time; Intel takes 44 min).
# Faster compresses the time between scans, and the motion prior bounds a step by speed x time:
# at 20x, Intel scores 0.25 m instead of 0.10 (the same scans replayed at 20x with their own
# stamps score 0.1013, so it is the time, not the driver).
# Prints the relation error of the live run and of `richmap slam --no-odometry` on the same log.
# Stamps: the live trajectory is in host time; fake-hokuyo writes when it sent each scan and
# that scan's log stamp, and the device stamps a scan one sweep (25 ms) before it sends it, so
# each live pose is matched to the scan sent nearest 25 ms after it.
set -euo pipefail
cd "$(dirname "$0")/.."
log=${1:?usage: bench/live_laser.sh LOG RELATIONS [SPEED] [FAULT FLAGS...]}
relations=${2:?usage: bench/live_laser.sh LOG RELATIONS [SPEED] [FAULT FLAGS...]}
speed=${3:-1}
shift 3 || shift $#
richmap=${RICHMAP:-build/richmap}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

"$richmap" fake-hokuyo --log "$log" --port 0 --speed "$speed" --exit-when-done --linger 3 \
  --sent-stamps "$work/sent.txt" "$@" >"$work/fake.out" 2>&1 &
fake=$!
for _ in $(seq 100); do grep -q 'serving' "$work/fake.out" 2>/dev/null && break; sleep 0.1; done
port=$(grep -o '127.0.0.1:[0-9]*' "$work/fake.out" | cut -d: -f2)
start=$(date +%s.%N)
# A log GMapping thinned to moving scans has gaps of up to 14 s: not a stall.
"$richmap" serve --laser "scip2://127.0.0.1:$port" --laser-stall-timeout 30 --port 0 --out-trajectory "$work/live.traj" >"$work/serve.out" 2>&1 &
serve=$!
for _ in $(seq 100); do grep -q 'http://' "$work/serve.out" 2>/dev/null && break; sleep 0.1; done
http=$(grep -o 'localhost:[0-9]*' "$work/serve.out" | head -1 | cut -d: -f2)
wait $fake
curl -s "localhost:$http/api/v1/status" >"$work/status.json"
kill -INT $serve
wait $serve || true
end=$(date +%s.%N)
cat "$work/fake.out"
python3 - "$work" <<'PY'
import bisect, json, sys
work = sys.argv[1]
sweep = 0.025
sent = [tuple(map(float, l.split())) for l in open(f"{work}/sent.txt")]
hosts = [h for h, _ in sent]
out = open(f"{work}/live-logtime.traj", "w")
n = 0
for line in open(f"{work}/live.traj"):
    if line.startswith("#"): continue
    t, x, y, th = map(float, line.split())
    want = t + sweep
    i = bisect.bisect_left(hosts, want)
    best = min((j for j in (i - 1, i) if 0 <= j < len(hosts)), key=lambda j: abs(hosts[j] - want))
    if abs(hosts[best] - want) < 0.02:
        out.write(f"{sent[best][1]:.6f} {x} {y} {th}\n"); n += 1
out.close()
s = json.load(open(f"{work}/status.json"))
src, m = s["source"], s["mapper"]
print(f"live: {n} poses matched to sent scans; source {src['messages']} scans, {src['frames_dropped']} dropped, "
      f"{src['connections']} connection(s), clock offset {src['clock_offset_seconds']}; mapper {m['processed']}/{m['scans']} "
      f"processed, {m['dropped']} dropped from its queue; last error: {src['last_error'] or 'none'}")
PY
echo "live wall time: $(python3 -c "print(round($end - $start, 1))") s"
echo "live:    $("$richmap" eval --trajectory "$work/live-logtime.traj" --relations "$relations" --max-dt 0.015 | python3 -c 'import json,sys; r=json.load(sys.stdin)["relations"]; print(r["used"], "relations, translation", round(r["translation_meters"]["mean"],4), "+-", round(r["translation_meters"]["std"],4), "m, rotation", round(r["rotation_degrees"]["mean"],2), "deg")')"
"$richmap" slam --backend rbpf --log "$log" --no-odometry --out-trajectory "$work/offline.traj" >/dev/null 2>&1
echo "offline: $("$richmap" eval --trajectory "$work/offline.traj" --relations "$relations" --max-dt 0.015 | python3 -c 'import json,sys; r=json.load(sys.stdin)["relations"]; print(r["used"], "relations, translation", round(r["translation_meters"]["mean"],4), "+-", round(r["translation_meters"]["std"],4), "m, rotation", round(r["rotation_degrees"]["mean"],2), "deg")')"
