#!/usr/bin/env bash
# `richmap serve --laser scip2://127.0.0.1:PORT` against `richmap fake-hokuyo` serving a short
# simulated laser-only log of the warehouse (a corridor without odometry is degenerate for any
# scan matcher, offline too): the server maps it live with no odometry, its status shows the
# device, and the trajectory it holds at the end lies on the simulator's truth.
# Synchronisation is on the processes' own output (a blocking read of their first line) and on
# their exit, never on a sleep.
#   live_laser.sh RICHMAP OUT_DIR [fake-hokuyo fault flags...]
set -euo pipefail
richmap=$1 out=$2
shift 2
# --via-robot-json: give serve the laser and its mounting in a robot.json instead of flags.
via_robot=0
if [ "${1:-}" = "--via-robot-json" ]; then via_robot=1; shift; fi
rm -rf "$out" && mkdir -p "$out"
cleanup() { kill $(jobs -p) 2>/dev/null || true; }
trap cleanup EXIT

"$richmap" sim --world warehouse --duration 25 --seed 3 --laser-only --no-odometry \
  --out-log "$out/c.log" --out-truth "$out/c.truth" >/dev/null

mkfifo "$out/fake.pipe" "$out/serve.pipe"
"$richmap" fake-hokuyo --log "$out/c.log" --port 0 --speed 1 --exit-when-done --linger 2 --sent-stamps "$out/sent.txt" "$@" \
  >"$out/fake.pipe" 2>"$out/fake.err" &
fake=$!
exec 3<"$out/fake.pipe"
read -r -u 3 line || { echo "fake-hokuyo did not start: $(cat "$out/fake.err")"; exit 1; }
echo "$line"
address=$(grep -o 'scip2://[0-9.:]*' <<<"$line")

# The simulator's laser sits 0.2 m ahead of the robot's centre, 0.3 m up (config/simulator.json).
devices=(--laser "$address" --laser-mount 0.2,0,0.3,0)
if [ $via_robot = 1 ]; then
  printf '{"laser": {"uri": "%s", "mount": {"x_meters": 0.2, "z_meters": 0.3}}, "odometry": "none"}\n' "$address" >"$out/robot.json"
  devices=(--robot "$out/robot.json")
fi
"$richmap" serve "${devices[@]}" --port 0 --particles 10 --out-trajectory "$out/live.traj" \
  >"$out/serve.pipe" 2>"$out/serve.err" &
serve=$!
exec 4<"$out/serve.pipe"
read -r -u 4 line || { echo "serve did not start: $(cat "$out/serve.err")"; exit 1; }
echo "$line"
http=$(grep -o 'localhost:[0-9]*' <<<"$line" | head -1)

wait $fake  # every scan sent, and the linger past
cat <&3
status=$(curl -sf "http://$http/api/v1/status")
kill -INT $serve
wait $serve
python3 - "$status" "$out" <<'PY'
import json, sys
s, out = json.loads(sys.argv[1]), sys.argv[2]
src, m = s["source"], s["mapper"]
print("source:", {k: src[k] for k in ("messages", "frames_dropped", "connections", "device", "clock_offset_seconds", "last_error")})
print("mapper:", {k: m[k] for k in ("scans", "processed", "dropped")})
assert src["device"].startswith("UTM-30LX"), "the device's identity is not in the status"
assert src["clock_offset_seconds"] is not None, "no clock offset in the status"
# On a loaded machine the mapper may fall behind a 40 Hz laser and drop the oldest scans
# (its queue's policy); it still maps.
assert m["processed"] >= 3, "the mapper processed too few scans"
assert m["refused"]["scans"] == 0, "the mapper refused scans the driver delivered"
PY
# The live stamps are host time, the truth's simulated time: fake-hokuyo wrote when it sent
# each scan and that scan's log stamp; the device stamps a sweep one period (25 ms) before it
# sends it, so each pose is the scan sent nearest 25 ms after its stamp.
python3 - "$out" <<'PY'
import bisect, math, sys
out = sys.argv[1]
live = [tuple(map(float, l.split())) for l in open(f"{out}/live.traj") if not l.startswith("#")]
sent = [tuple(map(float, l.split())) for l in open(f"{out}/sent.txt")]
hosts = [h for h, _ in sent]
truth = {}
for l in open(f"{out}/c.truth"):
    if l.startswith("#"): continue
    t, x, y, th = map(float, l.split())
    truth[round(t, 6)] = (x, y, th)
pairs = []
for t, x, y, th in live:
    i = bisect.bisect_left(hosts, t + 0.025)
    j = min((k for k in (i - 1, i) if 0 <= k < len(hosts)), key=lambda k: abs(hosts[k] - t - 0.025))
    if abs(hosts[j] - t - 0.025) < 0.01 and round(sent[j][1], 6) in truth:
        pairs.append(((x, y, th), truth[round(sent[j][1], 6)]))
print(f"{len(live)} live poses, {len(pairs)} matched to the scans sent")
assert len(pairs) >= 100, "too few live poses to compare"
# Both trajectories start at the robot's first pose: compare in that frame.
(lx0, ly0, lt0), (tx0, ty0, tt0) = pairs[0]
def local(x, y, x0, y0, t0):
    dx, dy = x - x0, y - y0
    return (math.cos(-t0) * dx - math.sin(-t0) * dy, math.sin(-t0) * dx + math.cos(-t0) * dy)
errors = []
for (x, y, _), (tx, ty, _) in pairs:
    a, b = local(x, y, lx0, ly0, lt0), local(tx, ty, tx0, ty0, tt0)
    errors.append(math.hypot(a[0] - b[0], a[1] - b[1]))
mean = sum(errors) / len(errors)
print(f"live trajectory against the truth: mean error {mean:.3f} m, max {max(errors):.3f} m")
assert mean < 0.15, "the live map's trajectory is off the truth"
PY
