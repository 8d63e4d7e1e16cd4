#!/usr/bin/env bash
# The thermal camera into the map: `serve --laser` (fake-hokuyo serving a simulated laser-only
# log) with `--thermal gige://127.0.0.1` — Aravis's own fake GigE Vision camera on loopback —
# and a calibration placing that camera on the laser. The fake's Mono16 counts, read as raw
# counts with the camera's constants, must reach the temperature
# layer of the map written at the end: the fake's ramp spans all 16 bits, so read as counts of
# 1 mK from 300 K every pixel is 26.9..92.4 C — a band no unobserved or invented cell falls in.
# Synchronisation is on the processes' output and exit, never on a sleep.
#   live_thermal.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cleanup() { kill $(jobs -p) 2>/dev/null || true; }
trap cleanup EXIT
command -v arv-fake-gv-camera-0.8 >/dev/null || { echo "arv-fake-gv-camera-0.8 missing: install aravis-tools (scripts/install-deps.sh does)"; exit 1; }

"$richmap" sim --world warehouse --duration 20 --seed 5 --laser-only --no-odometry --out-log "$out/w.log" >/dev/null
arv-fake-gv-camera-0.8 -i 127.0.0.1 -s RICHMAPT >"$out/gige.out" 2>&1 &

# The fake is 512x512 with a 25 degree field, looking along the laser's x axis, 5 cm above it.
cat >"$out/rig.yaml" <<'YAML'
%YAML:1.0
---
thermal:
  image_width: 512
  image_height: 512
  camera_matrix: !!opencv-matrix
    rows: 3
    cols: 3
    dt: d
    data: [1155., 0., 256., 0., 1155., 256., 0., 0., 1.]
  distortion_coefficients: !!opencv-matrix
    rows: 1
    cols: 5
    dt: d
    data: [0, 0, 0, 0, 0]
  laser_to_camera_rotation: !!opencv-matrix
    rows: 3
    cols: 3
    dt: d
    data: [0, -1, 0, 0, 0, -1, 1, 0, 0]
  laser_to_camera_translation: !!opencv-matrix
    rows: 3
    cols: 1
    dt: d
    data: [0, 0.05, 0]
YAML

mkfifo "$out/fake.pipe" "$out/serve.pipe"
"$richmap" fake-hokuyo --log "$out/w.log" --port 0 --speed 1 --exit-when-done --linger 2 >"$out/fake.pipe" 2>"$out/fake.err" &
fake=$!
exec 3<"$out/fake.pipe"
read -r -u 3 line || { echo "fake-hokuyo did not start: $(cat "$out/fake.err")"; exit 1; }
laser=$(grep -o 'scip2://[0-9.:]*' <<<"$line")

"$richmap" serve --laser "$laser" --laser-mount 0.2,0,0.3,0 --thermal "gige://127.0.0.1?units=raw&kelvin-per-count=0.001&kelvin-offset=300" \
  --calibration "$out/rig.yaml" --port 0 --particles 10 --out-map "$out/live" >"$out/serve.pipe" 2>"$out/serve.err" &
serve=$!
exec 4<"$out/serve.pipe"
read -r -u 4 line || { echo "serve did not start: $(cat "$out/serve.err")"; exit 1; }
http=$(grep -o 'localhost:[0-9]*' <<<"$line" | head -1)
wait $fake
cat <&3
status=$(curl -sf "http://$http/api/v1/status")
kill -INT $serve
wait $serve
python3 - "$status" "$out/live.temperature.pfm" <<'PY'
import json, math, struct, sys
s = json.loads(sys.argv[1])
thermal = [d for d in s["devices"] if d["description"].startswith("thermal")]
assert thermal, "no thermal device in the status"
t = thermal[0]
print("thermal:", {k: t.get(k) for k in ("description", "connected", "messages", "frames_dropped", "rate_hz", "device", "last_error")})
print("mapper refused:", s["mapper"]["refused"])
print("laser:", {k: s["source"][k] for k in ("messages", "frames_dropped", "connections", "last_error")})
assert t["messages"] >= 10, "the thermal camera delivered too few frames"
with open(sys.argv[2], "rb") as f:
    assert f.readline().strip() == b"Pf"
    w, h = map(int, f.readline().split())
    scale = float(f.readline())
    data = f.read()
fmt = ("<" if scale < 0 else ">") + "%df" % (w * h)
cells = [c for c in struct.unpack(fmt, data[: 4 * w * h]) if not math.isnan(c)]
print(f"temperature layer: {len(cells)} cells known, {min(cells, default=float('nan')):.1f}..{max(cells, default=float('nan')):.1f} C")
assert len(cells) >= 50, "the fake camera's temperatures did not reach the map"
assert all(26.8 <= c <= 92.5 for c in cells), "a cell holds a temperature the camera never showed"
PY
