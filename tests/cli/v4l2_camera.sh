#!/usr/bin/env bash
# `serve --camera front_camera=v4l2:///dev/videoN` on a real camera: its frames reach the
# console's front feed and the device's status. Build machines have no camera: with no
# /dev/video* this exits 77 and ctest reports the test as skipped, not passed. The session's
# logic runs everywhere against a scripted device (tests/drivers/camera/v4l2_test.cpp).
#   v4l2_camera.sh RICHMAP OUT_DIR [DEVICE]
set -euo pipefail
richmap=$1 out=$2
device=${3:-$(ls /dev/video* 2>/dev/null | head -1 || true)}
if [ -z "$device" ] || [ ! -c "$device" ]; then
  echo "no V4L2 device (/dev/video*) on this machine: skipped"
  exit 77
fi
rm -rf "$out" && mkdir -p "$out"
cleanup() { kill $(jobs -p) 2>/dev/null || true; }
trap cleanup EXIT
mkfifo "$out/s.pipe" "$out/fake.pipe"
"$richmap" sim --world warehouse --duration 10 --laser-only --no-odometry --out-log "$out/w.log" >/dev/null
"$richmap" fake-hokuyo --log "$out/w.log" --port 0 --loop >"$out/fake.pipe" 2>"$out/fake.err" &
exec 4<"$out/fake.pipe"
read -r -u 4 line || { echo "fake-hokuyo did not start: $(cat "$out/fake.err")"; exit 1; }
laser=$(grep -o 'scip2://[0-9.:]*' <<<"$line")
"$richmap" serve --laser "$laser" --camera "front_camera=v4l2://$device?width=640&height=480" --port 0 --host 127.0.0.1 \
  >"$out/s.pipe" 2>"$out/s.err" &
exec 5<"$out/s.pipe"
read -r -u 5 line || { echo "the server did not start: $(cat "$out/s.err")"; exit 1; }
s=$(grep -o 'http://127.0.0.1:[0-9]*/' <<<"$line" | head -1 | sed 's|http://||; s|/||')
parts=$(curl -s --max-time 60 "http://$s/api/v1/feeds/front.mjpg" | grep -a -m 20 -c -- '--richmapframe' || true)
echo "front feed from $device: $parts frames"
curl -s "http://$s/api/v1/status" | python3 -c '
import json, sys
cam = json.load(sys.stdin)["devices"][0]
print({k: cam[k] for k in ("description", "connected", "messages", "frames_dropped", "rate_hz", "last_error")})
'
[ "$parts" -ge 20 ] || { echo "FAIL: $parts frames from $device"; exit 1; }
