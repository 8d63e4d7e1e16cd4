#!/usr/bin/env bash
# richmap calibrate on the simulator's calibration scene: both cameras' intrinsics from the
# log's frames, then both laser->camera transforms (Zhang & Pless) with those estimated
# intrinsics, against the rig the simulator used: fx within 0.5 %, rotation within 0.2 deg,
# translation within 5 mm. And bad input, each refused naming the cause. (What the estimate
# costs in wall temperature is tests/mapping/fusion/calibration_error_simulation_test.cpp.)
#   calibrate_scene.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$richmap" sim --world calibration --calibration-poses 40 --seed 2 --out-log scene.log --out-calibration true.yaml
for camera in thermal visible; do
  "$richmap" calibrate intrinsics --log scene.log --board 9x6 --square-meters 0.1 --camera $camera --out est.yaml >"intrinsics-$camera.json"
done
for camera in thermal visible; do
  "$richmap" calibrate extrinsics --log scene.log --board 9x6 --square-meters 0.1 --camera $camera --out est.yaml \
    --report "report-$camera" >"extrinsics-$camera.json"
done
python3 - <<'PY'
import json, math, re
def section(text, name):
    body = text.split(name + ":")[1]
    nums = lambda key: [float(x) for x in re.search(key + r":.*?data: \[([^\]]*)\]", body, re.S).group(1).split(",")]
    return nums("camera_matrix"), nums("laser_to_camera_rotation"), nums("laser_to_camera_translation")
true, est = open("true.yaml").read(), open("est.yaml").read()
failed = False
for camera in ("thermal", "visible"):
    k0, r0, t0 = section(true, camera)
    k1, r1, t1 = section(est, camera)
    fx = abs(k1[0] - k0[0]) / k0[0]
    trace = sum(r0[i] * r1[i] for i in range(9))  # trace(R0^T R1)
    rotation = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
    translation = math.dist(t0, t1)
    ji = json.load(open(f"intrinsics-{camera}.json")); je = json.load(open(f"extrinsics-{camera}.json"))
    print(f"{camera}: fx {k1[0]:.2f} vs {k0[0]:.2f} ({100 * fx:.3f} %), intrinsics RMS {ji['rms_px']:.3f} px over {ji['views_used']} views; "
          f"rotation off {rotation:.3f} deg, translation off {1000 * translation:.2f} mm, laser-to-plane RMS "
          f"{1000 * je['laser_plane_rms_m']:.1f} mm over {je['views_used']} views")
    if fx > 0.005 or rotation > 0.2 or translation > 0.005:
        print(f"FAIL: {camera} outside the bar (fx 0.5 %, 0.2 deg, 5 mm)")
        failed = True
if failed: raise SystemExit(1)
PY
# The bad-input cases below need a log without a board.
"$richmap" sim --world warehouse --duration 3 --seed 4 --camera-rate 2 --thermal-rate 2 --out-log w.log 2>/dev/null
# Bad input: each exits non-zero naming the cause.
expect() {  # expect PATTERN COMMAND...
  local pattern=$1; shift
  if "$@" >/dev/null 2>err.txt; then echo "FAIL: '$*' succeeded"; exit 1; fi
  grep -q -- "$pattern" err.txt || { echo "FAIL: '$*' did not say '$pattern':"; cat err.txt; exit 1; }
  echo "refused as expected: $(head -c 200 err.txt)"
}
expect "no 10x7 board found" "$richmap" calibrate intrinsics --log scene.log --board 10x7 --square-meters 0.1 --camera thermal --out bad.yaml
expect "no 9x6 board found" "$richmap" calibrate intrinsics --log w.log --board 9x6 --square-meters 0.1 --camera visible --out bad.yaml
expect "inner corners" "$richmap" calibrate intrinsics --log scene.log --board 9by6 --square-meters 0.1 --camera thermal --out bad.yaml
expect "cannot open" "$richmap" calibrate extrinsics --log scene.log --board 9x6 --square-meters 0.1 --camera thermal --intrinsics not-there.yaml --out bad.yaml
{ printf '%%YAML:1.0\n---\n'; sed -n '/^visible:/,$p' true.yaml; } >visible-only.yaml
expect "no thermal section" "$richmap" calibrate extrinsics --log scene.log --board 9x6 --square-meters 0.1 --camera thermal --intrinsics visible-only.yaml --out bad.yaml
sed 's/data: \[721[^,]*/data: [.nan/' true.yaml >nan.yaml
expect "not finite" "$richmap" calibrate extrinsics --log scene.log --board 9x6 --square-meters 0.1 --camera thermal --intrinsics nan.yaml --out bad.yaml
expect "fits the board\|at least 3" "$richmap" calibrate extrinsics --log w.log --board 9x6 --square-meters 0.1 --camera visible --intrinsics true.yaml --out bad.yaml
mkdir -p mixed && cp "$(ls report-thermal/*.png | head -1)" mixed/a.png && cp "$(ls report-visible/*.png | head -1)" mixed/b.png
expect "one size" "$richmap" calibrate intrinsics --images mixed --board 9x6 --square-meters 0.1 --camera visible --out bad.yaml
echo "calibrate on the simulator's scene: all within the bar"
