#!/usr/bin/env bash
# `serve --camera NAME=http://...` reads an MJPEG stream — here our own server's
# /api/v1/feeds/front.mjpg — and passes its JPEGs through to its viewers unchanged. Server A
# simulates the warehouse; server B maps a fake-hokuyo laser and takes A's camera. Each wait is
# a blocking read of a process's output or of a stream (bounded by curl's --max-time).
#   camera_passthrough.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cleanup() { kill $(jobs -p) 2>/dev/null || true; }
trap cleanup EXIT
mkfifo "$out/a.pipe" "$out/b.pipe" "$out/fake.pipe"

"$richmap" serve --sim warehouse --port 0 --host 127.0.0.1 >"$out/a.pipe" 2>"$out/a.err" &
exec 3<"$out/a.pipe"
read -r -u 3 line || { echo "server A did not start: $(cat "$out/a.err")"; exit 1; }
a=$(grep -o '127.0.0.1:[0-9]*/' <<<"$line" | head -1 | tr -d /)

"$richmap" sim --world warehouse --duration 10 --laser-only --no-odometry --out-log "$out/w.log" >/dev/null
"$richmap" fake-hokuyo --log "$out/w.log" --port 0 --loop >"$out/fake.pipe" 2>"$out/fake.err" &
exec 4<"$out/fake.pipe"
read -r -u 4 line || { echo "fake-hokuyo did not start: $(cat "$out/fake.err")"; exit 1; }
laser=$(grep -o 'scip2://[0-9.:]*' <<<"$line")

"$richmap" serve --laser "$laser" --camera "front_camera=http://$a/api/v1/feeds/front.mjpg" --port 0 --host 127.0.0.1 \
  >"$out/b.pipe" 2>"$out/b.err" &
exec 5<"$out/b.pipe"
read -r -u 5 line || { echo "server B did not start: $(cat "$out/b.err")"; exit 1; }
b=$(grep -o 'http://127.0.0.1:[0-9]*/' <<<"$line" | head -1 | sed 's|http://||; s|/||')

# B's feed carries A's frames: read it until 20 parts went by (or 60 s, a failure).
parts=$(curl -s --max-time 60 "http://$b/api/v1/feeds/front.mjpg" | grep -a -m 20 -c -- '--richmapframe' || true)
echo "server B's front feed: $parts frames"
[ "$parts" -ge 20 ] || { echo "FAIL: B passed on $parts frames of A's camera"; exit 1; }
curl -s "http://$b/api/v1/status" | python3 -c '
import json, sys
s = json.load(sys.stdin)
cams = s["devices"]
print("B camera:", {k: cams[0][k] for k in ("description", "connected", "messages", "frames_dropped", "rate_hz", "last_error")})
assert cams and cams[0]["messages"] >= 20, "the camera device delivered too few frames"
'
