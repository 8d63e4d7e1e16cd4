#!/usr/bin/env bash
# `serve --record DIR` keeps what the mapper received; `richmap map --log DIR` (the same
# options) rebuilds the very same occupancy map and object instances from it, and
# `serve --replay DIR` plays the folder as one log. With the filter, and with the graph, whose
# optimisations land where the live ones did.
#   record_replay.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$richmap" serve --sim warehouse --duration 20 --speed 4 --detections ground-truth --backend rbpf --particles 10 --port 0 \
  --record rec --out-map live --exit-when-done
ls rec
[ -f rec/calibration.yaml ] || { echo "FAIL: the session holds no calibration"; exit 1; }
"$richmap" map --log rec --detections ground-truth --backend rbpf --particles 10 --out-map replay
cmp live.pgm replay.pgm || { echo "FAIL: the replayed occupancy differs from the live one"; exit 1; }
# Mapped with the graph (map's default), the filter's session says how to get the live map back.
"$richmap" map --log rec --detections ground-truth --out-map replay_graph 2>map_graph_of_rbpf.err
grep -q "keeps no landings.*--backend rbpf" map_graph_of_rbpf.err ||
  { cat map_graph_of_rbpf.err; echo "FAIL: map did not say the filter's session keeps no landings"; exit 1; }
python3 - <<'PY'
import json
live, replay = json.load(open("live.instances.json")), json.load(open("replay.instances.json"))
print(len(live["instances"]), "instances live,", len(replay["instances"]), "replayed")
assert live["instances"], "the warehouse tour passes objects in 20 s"
assert live["instances"] == replay["instances"], "the replayed instances differ from the live ones"
assert live["removed"] == replay["removed"], "the replayed removed instances differ"
PY
# The folder also replays live, as one log.
"$richmap" serve --replay rec --speed 0 --detections ground-truth --backend rbpf --particles 10 --port 0 --out-map served --exit-when-done
[ -f served.pgm ] || { echo "FAIL: serve --replay DIR wrote no map"; exit 1; }

# The graph back end, live: its optimisations run on a thread of their own and each is taken in
# at the first scan after it is done, which depends on the machine. The recording keeps where
# each landed (session-*.landings), and the replay lands each at the same scan. Replayed faster
# than real time the mapper may drop scans; the recording holds what it mapped. 140 s of the
# warehouse at 10 times its pace close the hall loop.
"$richmap" sim --world warehouse --duration 140 --laser-only --seed 3 --out-log tour.log >/dev/null
"$richmap" serve --replay tour.log --speed 10 --backend graph --port 0 --record graph_rec \
  --out-map graph_live --exit-when-done 2>serve_graph.err || { cat serve_graph.err; exit 1; }
ls graph_rec/session-*.landings >/dev/null || { echo "FAIL: the graph's session keeps no landings"; exit 1; }
grep -c '^LANDING' graph_rec/session-*.landings || { echo "FAIL: no optimisation landed live"; exit 1; }
"$richmap" map --log graph_rec --backend graph --out-map graph_replay 2>map_graph.err || { cat map_graph.err; exit 1; }
cat map_graph.err
python3 - <<'PY'
import re
err = open("map_graph.err").read()
m = re.search(r"closed (\d+) loops of \d+ searches; (\d+) optimisations", err)
assert m, "map --backend graph printed no graph summary"
assert int(m.group(2)) >= 2, "the warehouse tour should have been optimised at least twice, not " + m.group(2)
assert "land at the scans the recorded session's did" in err, "map did not follow the recorded landings"
assert "may differ from the live one" not in err, "the replay left the recorded landings"
PY
cmp graph_live.pgm graph_replay.pgm || { echo "FAIL: with the graph, the replayed occupancy differs from the live one"; exit 1; }
# Served again live, the folder's landings are followed too (the map is not compared: replayed
# live, the mapper may drop scans the recording holds).
"$richmap" serve --replay graph_rec --speed 0 --port 0 --out-map graph_served --exit-when-done 2>serve_replay.err ||
  { cat serve_replay.err; exit 1; }
grep -q "land at the scans the recorded session's did" serve_replay.err || { cat serve_replay.err; echo "FAIL: serve --replay DIR did not follow the landings"; exit 1; }
echo "record/replay: the same map"
