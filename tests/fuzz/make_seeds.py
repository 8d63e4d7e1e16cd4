#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/TARGET/*): small valid inputs of
each format, taken from the repo's own files (worlds, config, the console) and from lines in
the shapes `richmap sim` writes, shrunk so each seed is fast to mutate. Run from the repo top:
  python3 tests/fuzz/make_seeds.py
The seeds are committed; this script says how they were made. One more is not made here:
calibration_fuzzer/sim_rig.yaml is what `richmap sim --out-calibration` wrote (warehouse, seed 3)."""
import base64, json, math, os, shutil, struct, zlib

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = os.path.join(top, "tests", "fuzz", "corpus")


def write(target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def png16(width, height, counts):
    raw = b"".join(b"\0" + b"".join(struct.pack(">H", counts[y * width + x]) for x in range(width)) for y in range(height))
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
    ihdr = struct.pack(">IIBBBBB", width, height, 16, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def stamp(t):
    return f"{t:.6f} fuzz {t:.6f}"


def odom(t, x, y, th):
    return f"ODOM {x:.6f} {y:.6f} {th:.6f} 0.5 0.1 0 {stamp(t)}"


def robotlaser(t, x, y, th, beams=181):
    # A 10 x 8 m room seen from (x, y, th): the shape ROBOTLASER1 lines of `richmap sim` have.
    fov = math.radians(270)
    inc = fov / (beams - 1)
    ranges = []
    for i in range(beams):
        a = th - fov / 2 + i * inc
        d = (math.cos(a), math.sin(a))
        best = 30.0
        for wall, axis in ((5 - x, 0), (-5 - x, 0), (4 - y, 1), (-4 - y, 1)):
            if abs(d[axis]) > 1e-9 and wall / d[axis] > 0:
                best = min(best, wall / d[axis])
        ranges.append(f"{best:.3f}")
    pose = f"{x:.6f} {y:.6f} {th:.6f}"
    return (f"ROBOTLASER1 0 {-fov / 2:.9f} {fov:.9f} {inc:.9f} 30.000 0.010 0 {beams} " + " ".join(ranges) +
            f" 0 {pose} {pose} 0 0 0 0 0 {stamp(t)}")


def thermal(t, width=8, height=6, hot=False):
    counts = [2931 + (1000 if hot and x > width // 2 else 0) for y in range(height) for x in range(width)]
    payload = base64.b64encode(png16(width, height, counts)).decode()
    return f"RICHMAP_THERMAL thermal {width} {height} 0.100000000 0.000000 {payload} {stamp(t)}"


def camera(t, boxes, width=16, height=12):
    body = f"{len(boxes)}" + "".join(f" {c} 0.9000 {x:.2f} {y:.2f} {w:.2f} {h:.2f}" for c, x, y, w, h in boxes)
    return f"RICHMAP_CAMERA front_camera {width} {height} {body} - {stamp(t)}"


for target in os.listdir(out) if os.path.isdir(out) else []:
    for name in os.listdir(os.path.join(out, target)):
        if name != "sim_rig.yaml":
            os.remove(os.path.join(out, target, name))

# carmen_line_fuzzer: one line each.
write("carmen_line_fuzzer", "odom", odom(1.0, 1.5, -2.0, 0.3))
write("carmen_line_fuzzer", "robotlaser1", robotlaser(1.0, 0.5, 0.2, 0.1, beams=61))
write("carmen_line_fuzzer", "flaser", "FLASER 5 1.0 2.0 3.0 81.83 5.0 0.1 0.2 0.3 0.1 0.2 0.3 " + stamp(2.0))
write("carmen_line_fuzzer", "thermal", thermal(1.0))
write("carmen_line_fuzzer", "camera_boxes", camera(1.0, [("gas_cylinder", 2, 3, 4, 6), ("fire_extinguisher", 8, 1, 3, 5)]))
write("carmen_line_fuzzer", "camera_none", "RICHMAP_CAMERA front_camera 16 12 - - " + stamp(1.0))
write("carmen_line_fuzzer", "param", "PARAM robot_front_laser_max 30.0")

# log_pipeline_fuzzer: short logs with odometry, scans and both cameras at the fuzzer's sizes.
lines = []
for k in range(4):
    t = 1.0 + 0.1 * k
    x, th = 0.3 * k, 0.05 * k
    lines += [odom(t, x, 0.0, th), thermal(t, hot=k % 2 == 0), camera(t, [("gas_cylinder", 6, 3, 4, 6)]),
              robotlaser(t + 0.001, x, 0.0, th, beams=37)]
write("log_pipeline_fuzzer", "room_tour", "\n".join(lines) + "\n")
write("log_pipeline_fuzzer", "laser_only", "\n".join(robotlaser(1.0 + 0.05 * k, 0.1 * k, 0.0, 0.0, beams=37)
                                                     for k in range(4)) + "\n")

# calibration_fuzzer: sim_rig.yaml only (see above), the format as the program writes it.

# world_fuzzer and config_fuzzer: the repo's own files.
worlds = os.path.join(top, "drivers", "simulator", "worlds")
for name in sorted(os.listdir(worlds)):
    with open(os.path.join(worlds, name), "rb") as f:
        write("world_fuzzer", name, f.read())
with open(os.path.join(top, "config", "simulator.json"), "rb") as f:
    write("config_fuzzer", "simulator.json", f.read())
write("config_fuzzer", "partial.json", '{"laser": {"beam_count": 181, "rate_hz": 10}, "odometry": {"enabled": false}}')

# client_command_fuzzer: what the console sends.
write("client_command_fuzzer", "teleop", '{"type":"teleop","linear":0.4,"angular":-0.2}')
write("client_command_fuzzer", "resync", '{"type":"resync"}')

# http_router_fuzzer: FuzzedDataProvider bytes: token flag, method index, target, headers, body.
for name, target in (("status", "/api/v1/status"), ("png", "/api/v1/map/occupancy.png"),
                     ("pgm", "/api/v1/map/occupancy.pgm?token=secret-token"), ("yaml", "/api/v1/map/occupancy.yaml"),
                     ("objects", "/api/v1/objects"), ("trajectory", "/api/v1/trajectory"), ("index", "/index.html"),
                     ("traversal", "/../../etc/passwd"), ("js", "/js/main.js?x=1")):
    write("http_router_fuzzer", name, target + "\\" + "\n")

# camera_frame_fuzzer: sizes, then JPEG bytes — the console has none; a JPEG's skeleton.
write("camera_frame_fuzzer", "jpeg_header", b"\x10\x00\x0c\x00\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00\xff\xd9")
# scip2_fuzzer: a UTM-30LX's PP reply, an MD acknowledgment and a short scan, as on the wire.
def checksum(body):
    return chr((sum(body.encode()) & 0x3f) + 0x30)
def enc(v, n):
    return "".join(chr(((v >> (6 * (n - 1 - i))) & 0x3f) + 0x30) for i in range(n))
pp = "PP\n00P\n" + "".join(f"{k}:{v};{checksum(k + ':' + v)}\n" for k, v in (
    ("MODL", "UTM-30LX"), ("DMIN", "23"), ("DMAX", "60000"), ("ARES", "1440"), ("AMIN", "0"), ("AMAX", "1080"),
    ("AFRT", "540"), ("SCAN", "2400"))) + "\n"
data = "".join(enc(1000 + 50 * i, 3) for i in range(30))
lines = "".join(data[i:i + 64] + checksum(data[i:i + 64]) + "\n" for i in range(0, len(data), 64))
scan = "MD0525055401000\n99b\n" + enc(123456, 4) + checksum(enc(123456, 4)) + "\n" + lines + "\n"
write("scip2_fuzzer", "pp_ack_scan", pp + "MD0525055401000\n00P\n\n" + scan)

# state_file_fuzzer: a first byte of 1 says "wrap the rest as a state body" (the fuzzer makes
# the header and checksums); the body as server/state/state_codec.h lays it out.
def state_body(nodes, occupancy_tiles, instances, removed, sources):
    b = struct.pack("<QdI", 17, 12.5, 300) + struct.pack("<ddd", 1.0, 2.0, 0.5)
    b += struct.pack("<I", len(nodes)) + b"".join(struct.pack("<dddd", *n) for n in nodes)
    b += struct.pack("<dI", 0.05, len(occupancy_tiles))
    for tx, ty in occupancy_tiles:
        b += struct.pack("<ii", tx, ty) + struct.pack("<HHff", 2, 5, 0.01, -0.01) * 4096
    b += struct.pack("<dI", 0.05, 0) + struct.pack("<dI", 0.05, 0)  # temperature, objects: no tiles
    def instance(cls, ident):
        return struct.pack("<Bdddd", cls, 3.0, 4.0, 0.2, 0.8) + struct.pack("<ii", 6, ident) + struct.pack("<dd", 5.0, 11.0)
    b += struct.pack("<I", len(instances)) + b"".join(instance(c, i) for c, i in instances)
    b += struct.pack("<I", len(removed)) + b"".join(instance(c, i) + struct.pack("<d", 12.0) for c, i in removed)
    text = json.dumps(sources).encode()
    return b + struct.pack("<I", len(text)) + text
write("state_file_fuzzer", "no_tiles", b"\x01" + state_body([(1.0, 0, 0, 0), (2.0, 0.3, 0, 0.1)], [], [(1, 1), (2, 2)], [(1, 3)],
                                                           {"simulator": {"world": "warehouse", "time_seconds": 12.5}}))
write("state_file_fuzzer", "one_tile", b"\x01" + state_body([(1.0, 0, 0, 0)], [(0, -1)], [], [], {}))
print("seeds written to", out)
