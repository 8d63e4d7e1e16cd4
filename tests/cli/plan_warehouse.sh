#!/usr/bin/env bash
# A plan of the simulated warehouse, printed at 1:100 on A3, measured on the page: rendered by
# pdftoppm at 100 dpi, the hall's west and east walls (20 m apart in the world) must stand
# 200 mm apart within 1 %; pdftotext must find the scale, the title and the legend; the SVG's
# walls group must span the building's extent in mm at 1:100 within 1 %; the GeoJSON must pass RFC 7946's rules. Then bad input, refused by name.
#   plan_warehouse.sh RICHMAP OUT_DIR
set -euo pipefail
richmap=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
cd "$out"
"$richmap" sim --world warehouse --duration 150 --no-camera-images --thermal-rate 10 --out-log w.log --out-calibration rig.yaml >/dev/null
"$richmap" map --log w.log --out-map w --calibration rig.yaml --detections ground-truth --particles 10 >/dev/null
"$richmap" plan --map w --out w.pdf --scale 100 --paper A3 --title "Warehouse Nord" --layers walls,temperature,objects,removed,path,annotations
"$richmap" plan --map w --out w.svg --scale 100 --paper A3
"$richmap" plan --map w --out w.geojson --anchor 52.52,13.405,0
pdftoppm -r 100 -gray -singlefile w.pdf page
pdftotext w.pdf page.txt
python3 - <<'PY'
import json, re, sys
failed = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: failed.append(what)

# The page: columns of dark pixels inside the drawing area are the long north-south walls.
data = open("page.pgm", "rb").read()
fields = data.split(maxsplit=4)
assert fields[0] == b"P5", "pdftoppm -gray wrote no PGM"
width, height = int(fields[1]), int(fields[2])
pixels = fields[4][: width * height]
px_per_mm = 100 / 25.4
# The drawing area starts 10 mm in and is framed; look 2 mm inside the frame, left of the panel.
x0, x1 = int(12 * px_per_mm), int((420 - 10 - 62 - 4 - 2) * px_per_mm)
y0, y1 = int(12 * px_per_mm), int((297 - 12) * px_per_mm)
counts = [0] * width
for y in range(y0, y1):
    row = pixels[y * width : (y + 1) * width]
    for x in range(x0, x1):
        if row[x] < 100:
            counts[x] += 1
def centre(lo, hi):
    weight = sum(counts[lo:hi]) or 1
    return sum(x * counts[x] for x in range(lo, hi)) / weight
peak_west = max(range(x0, x1), key=lambda x: counts[x])
# The other long wall: the strongest column at least 150 mm away.
far = [x for x in range(x0, x1) if abs(x - peak_west) > 150 * px_per_mm]
peak_east = max(far, key=lambda x: counts[x])
west, east = sorted((centre(peak_west - 4, peak_west + 5), centre(peak_east - 4, peak_east + 5)))
distance_mm = (east - west) / px_per_mm
check(abs(distance_mm - 200.0) <= 2.0, f"hall west to east wall on paper: {distance_mm:.2f} mm (true 200 mm at 1:100, 1 % = 2 mm)")
text = open("page.txt", encoding="utf-8").read()
for word in ("1:100", "Warehouse Nord", "Legend", "Fire extinguisher", "Gas cylinder", "Hot zone"):
    check(word in text, f"pdftotext finds '{word}'")

# The SVG's walls group, in millimetres.
svg = open("w.svg", encoding="utf-8").read()
check('viewBox="0 0 ' in svg and 'mm"' in svg, "the SVG's size is in mm with a viewBox in mm")
group = svg[svg.index('<g id="walls">') : svg.index("</g>", svg.index('<g id="walls">'))]
xs, ys = [], []
for x, y in re.findall(r"[ML](-?[0-9.]+) (-?[0-9.]+)", group):
    xs.append(float(x)); ys.append(float(y))
w, h = max(xs) - min(xs), max(ys) - min(ys)
# The laser sees the outer walls' inner faces, 20 x 18 m apart; the map's wall cells lie
# just beyond them, so the traced walls span 20.1 x 18.1 m (a 5 cm cell each side).
check(abs(w - 201.0) <= 2.01, f"SVG walls group {w:.1f} mm wide (20.1 m at 1:100: 201 mm, 1 %)")
check(abs(h - 181.0) <= 1.81, f"SVG walls group {h:.1f} mm high (18.1 m at 1:100: 181 mm, 1 %)")
for layer in ("walls", "temperature", "objects", "path", "annotations"):
    check(f'<g id="{layer}">' in svg, f"SVG layer group '{layer}'")

# RFC 7946: a FeatureCollection of Features; positions [lon, lat]; closed rings of 4 or more,
# exterior counter-clockwise; no crs member.
g = json.load(open("w.geojson"))
ok = g["type"] == "FeatureCollection" and "crs" not in g
kinds = {}
def position(p):
    return isinstance(p, list) and len(p) == 2 and -180 <= p[0] <= 180 and -90 <= p[1] <= 90
for f in g["features"]:
    ok &= f["type"] == "Feature" and isinstance(f["properties"], dict)
    geometry = f["geometry"]
    kinds[f["properties"]["layer"]] = kinds.get(f["properties"]["layer"], 0) + 1
    c = geometry["coordinates"]
    if geometry["type"] == "Point":
        ok &= position(c)
    elif geometry["type"] == "LineString":
        ok &= len(c) >= 2 and all(position(p) for p in c)
    elif geometry["type"] == "Polygon":
        for i, ring in enumerate(c):
            area = sum(ring[k][0] * ring[k + 1][1] - ring[k + 1][0] * ring[k][1] for k in range(len(ring) - 1))
            ok &= len(ring) >= 4 and ring[0] == ring[-1] and all(position(p) for p in ring) and ((area > 0) == (i == 0))
    else:
        ok = False
check(ok, "GeoJSON follows RFC 7946 (types, [lon, lat] positions, closed right-hand rings)")
check(kinds.get("wall", 0) > 10 and kinds.get("object", 0) >= 4 and kinds.get("path", 0) == 1,
      f"GeoJSON holds walls, objects and the path: {kinds}")
check(kinds.get("hot_zone", 0) >= 1, "GeoJSON holds the heated hall wall as a hot zone")
sys.exit(1 if failed else 0)
PY
expect() {  # expect MESSAGE COMMAND...: fails with a message containing MESSAGE
  local want=$1; shift
  if "$@" 2>err.txt; then echo "FAIL: $* succeeded"; exit 1; fi
  grep -q -- "$want" err.txt || { echo "FAIL: '$want' not in: $(cat err.txt)"; exit 1; }
  echo "ok   refused: $want"
}
expect "nowhere.yaml" "$richmap" plan --map nowhere --out x.pdf
expect "scale must be" "$richmap" plan --map w --out x.pdf --scale 7
expect "must end in" "$richmap" plan --map w --out x.png
expect "anchor" "$richmap" plan --map w --out x.geojson --anchor 95,0,0
head -c 100 w.pgm >cut.pgm && sed 's/image: w.pgm/image: cut.pgm/' w.yaml >cut.yaml
expect "truncated" "$richmap" plan --map cut --out x.pdf
echo "plan_warehouse: all checks passed"
