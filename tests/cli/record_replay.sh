#!/usr/bin/env bash
# `serve --record DIR` keeps what the mapper received; `richmap map --log DIR` (the same
# options) rebuilds the very same occupancy map and object instances from it, and
# `serve --replay DIR` plays the folder as one log.
#   record_replay.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$richmap" serve --sim warehouse --duration 20 --speed 4 --detections ground-truth --particles 10 --port 0 \
  --record rec --out-map live --exit-when-done
ls rec
[ -f rec/calibration.yaml ] || { echo "FAIL: the session holds no calibration"; exit 1; }
"$richmap" map --log rec --detections ground-truth --particles 10 --out-map replay
cmp live.pgm replay.pgm || { echo "FAIL: the replayed occupancy differs from the live one"; exit 1; }
python3 - <<'PY'
import json
live, replay = json.load(open("live.instances.json")), json.load(open("replay.instances.json"))
print(len(live["instances"]), "instances live,", len(replay["instances"]), "replayed")
assert live["instances"], "the warehouse tour passes objects in 20 s"
assert live["instances"] == replay["instances"], "the replayed instances differ from the live ones"
assert live["removed"] == replay["removed"], "the replayed removed instances differ"
PY
# The folder also replays live, as one log.
"$richmap" serve --replay rec --speed 0 --detections ground-truth --particles 10 --port 0 --out-map served --exit-when-done
[ -f served.pgm ] || { echo "FAIL: serve --replay DIR wrote no map"; exit 1; }
echo "record/replay: the same map"
