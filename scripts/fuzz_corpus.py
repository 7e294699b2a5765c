"""Seed corpora for fuzz/ (called by scripts/fuzz-corpus): root data out writers."""
import bz2, gzip, io, json, os, struct, sys, zipfile, zlib, glob

root, data, out, writers = sys.argv[1:5]


def put(target, name, blob):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(blob if isinstance(blob, bytes) else blob.encode())


def head(blob, n):
    """The first n bytes of text, cut after the last whole line."""
    cut = blob[:n]
    return cut[: cut.rfind(b"\n") + 1] if b"\n" in cut else cut


def npy(arr_bytes, descr, shape):
    shp = "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
    d = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shp)
    d += " " * ((64 - (10 + len(d) + 1) % 64) % 64) + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(d)) + d.encode() + arr_bytes


def npz(members, deflate):
    b = io.BytesIO()
    with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED if deflate else zipfile.ZIP_STORED) as z:
        for name, blob in members.items():
            z.writestr(name + ".npy", blob)
    return b.getvalue()


def png_gray(w, h, value):
    rows = b"".join(b"\x00" + bytes([value]) * w for _ in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def mat_element(kind, payload):
    pad = (8 - len(payload) % 8) % 8
    return struct.pack("<II", kind, len(payload)) + payload + b"\0" * pad


def mat_matrix(name, rows, cols, values):
    """A miMATRIX element of doubles (values column-major)."""
    sub = (mat_element(6, struct.pack("<II", 6, 0)) + mat_element(5, struct.pack("<ii", rows, cols))
           + mat_element(1, name.encode())
           + mat_element(9, struct.pack("<%dd" % len(values), *values)))
    return struct.pack("<II", 14, len(sub)) + sub


def mat_struct(name, fields, elements):
    """A 1×N struct array; elements: [{field: (rows, cols, values)}] (THOR's lidar)."""
    width = 32
    names = b"".join(f.encode().ljust(width, b"\0") for f in fields)
    sub = (mat_element(6, struct.pack("<II", 2, 0))
           + mat_element(5, struct.pack("<ii", 1, len(elements))) + mat_element(1, name.encode())
           + struct.pack("<HHi", 5, 4, width) + mat_element(1, names))  # small element: 4 bytes
    for e in elements:
        for f in fields:
            sub += mat_matrix("", *e[f])
    return struct.pack("<II", 14, len(sub)) + sub


def mat_v5(variables, compress=False, structs=()):
    """A MATLAB v5 file of double matrices {name: (rows, cols, values column-major)} and
    struct arrays [(name, fields, elements)]; compress: each variable in a miCOMPRESSED
    (zlib) element, as MATLAB's default -v7 writes them."""
    body = b""
    elements = [mat_matrix(n, *v) for n, v in variables.items()]
    elements += [mat_struct(*s) for s in structs]
    for e in elements:
        body += struct.pack("<II", 15, len(zlib.compress(e))) + zlib.compress(e) if compress else e
    header = b"MATLAB 5.0 MAT-file, pfslam fuzz seed".ljust(116, b" ") + b"\0" * 8
    return header + struct.pack("<H", 0x0100) + b"IM" + body


def archive(files):
    """The "@@@ path" folder archive of fuzz/fuzz_files.h."""
    return b"".join(b"@@@ " + n.encode() + b"\n" + c + (b"" if c.endswith(b"\n") else b"\n")
                    for n, c in files.items())


# CARMEN: heads of the shared logs (decompressed), and the same compressed.
logs = {}
for f in sorted(glob.glob(os.path.join(data, "carmen", "*.clf.bz2"))):
    name = os.path.basename(f).split(".")[0]
    with bz2.open(f) as z:
        logs[name] = head(z.read(200000), 12000)
lines = open(os.path.join(root, "fuzz/corpus/carmen_line/lines.txt"), "rb").read()
logs["lines"] = lines
# The bzip2 seeds use 100 kB blocks ("BZh1", level 1; 4 KB of text is one block at any
# level): a decoder allocates 4 bytes per block byte when the stream opens, so level 9's
# 3.6 MB made every execution a fresh 3.6 MB mapping under ASan. streams.bz2 keeps
# level 9, so the large-block header is still a seed.
for name, text in logs.items():
    put("carmen_file", name + ".clf", text)
    put("compressed", name + ".gz", gzip.compress(text[:4000]))
    put("compressed", name + ".bz2", bz2.compress(text[:4000], 1))
put("compressed", "members.gz", gzip.compress(b"a\n") + gzip.compress(b"b\n"))
put("compressed", "streams.bz2", bz2.compress(b"a\n", 9) + bz2.compress(b"b\n", 9))
put("compressed", "plain.txt", lines[:500])

# Relations: heads of the shared relations files.
for f in sorted(glob.glob(os.path.join(data, "carmen", "*.relations"))):
    put("relations", os.path.basename(f), head(open(f, "rb").read(), 3000))

# npz: small generated archives, stored and deflated, plus a small shared one.
t = struct.pack("<4d", 0.0, 0.025, 0.05, 0.075)
members = {"time_stamps": npy(t, "<f8", [4]),
           "counts": npy(struct.pack("<8i", *range(8)), "<i4", [4, 2]),
           "ranges": npy(struct.pack("<6f", 1, 2, 3, 4, 5, 6), "<f4", [2, 3])}
put("npz", "deflated.npz", npz(members, True))
put("npz", "stored.npz", npz(members, False))
enc = os.path.join(data, "ucsd_pr2", "Encoders20.npz")
if os.path.exists(enc) and os.path.getsize(enc) < 65536:
    put("npz", "Encoders20.npz", open(enc, "rb").read())

# MAT: generated v5 files with THOR's variables (joint: ts, head_angles; lidar: a struct
# array of t, scan 1×1081, delta_pose), plain and zlib-compressed; fuzz_mat reads each
# input as both files of a THOR run. (The shared 154 KB joint file is left out: at
# -max_len 8192 it would only be cut.)
joint_vars = {"ts": (1, 3, [0.0, 0.1, 0.2]), "head_angles": (2, 3, [0.0, 0.1] * 3)}
lidar = ("lidar", ["t", "scan", "delta_pose"],
         [{"t": (1, 1, [0.05 * k]), "scan": (1, 1081, [1.0 + 0.001 * b for b in range(1081)]),
           "delta_pose": (1, 3, [0.01 * k, 0.0, 0.001])} for k in range(2)])
put("mat", "tiny.mat", mat_v5(joint_vars))
put("mat", "tiny_zlib.mat", mat_v5(joint_vars, compress=True))
put("mat", "run_zlib.mat", mat_v5(joint_vars, compress=True, structs=[lidar]))

# KAIST: the shared param/ folder with small generated sensor_data CSVs.
param = {}
for f in sorted(glob.glob(os.path.join(data, "kaist_car", "param", "*"))):
    param["param/" + os.path.basename(f)] = open(f, "rb").read()
ns = [1544582648000000000 + i * 10000000 for i in range(5)]
sensor = {
    "sensor_data/encoder.csv": b"".join(b"%d,%d,%d\n" % (t, 100 + i, 100 + 2 * i)
                                        for i, t in enumerate(ns)),
    "sensor_data/fog.csv": b"".join(b"%d,0.0,0.0,0.001\n" % t for t in ns),
    "sensor_data/lidar.csv": b"".join(b"%d," % t + b",".join([b"10.5"] * 286) + b"\n"
                                      for t in ns),
}
put("kaist_folder", "param_and_streams", archive({**param, **sensor}))
put("kaist_folder", "encoder_only", archive({**param, "sensor_data/encoder.csv":
                                             sensor["sensor_data/encoder.csv"]}))

# Ground truth and TUM: the writers' outputs when available, else generated files.
tum = b"".join(b"%.3f %.3f 0 0 0 0 0 1\n" % (0.1 * i, 0.05 * i) for i in range(20))
sim = os.path.join(writers, "sim") if writers else ""
if sim and os.path.exists(os.path.join(sim, "groundtruth.tum")):
    tum = head(open(os.path.join(sim, "groundtruth.tum"), "rb").read(), 4000)
run_tum = os.path.join(writers, "run", "trajectory_pf.tum") if writers else ""
if run_tum and os.path.exists(run_tum):
    put("tum", "trajectory_pf.tum", head(open(run_tum, "rb").read(), 4000))
put("tum", "groundtruth.tum", tum)
gt = {"format": "pfslam-sim-groundtruth", "version": 1, "origin_x": -1.0, "origin_y": -1.0,
      "resolution": 0.25, "trajectory": "groundtruth.tum", "occupancy": "true_occupancy.png",
      "floor_colour": "true_floor.png"}
if sim and os.path.exists(os.path.join(sim, "groundtruth.json")):
    gt = json.load(open(os.path.join(sim, "groundtruth.json")))
    gt.update({"trajectory": "groundtruth.tum", "occupancy": "true_occupancy.png",
               "floor_colour": "true_floor.png"})
put("ground_truth", "folder", archive({"groundtruth.json": json.dumps(gt).encode(),
                                       "groundtruth.tum": tum,
                                       "true_occupancy.png": png_gray(8, 8, 255),
                                       "true_floor.png": png_gray(8, 8, 128)}))

# Options: every shipped preset and a few --set assignments.
for f in sorted(glob.glob(os.path.join(root, "resources", "presets", "*.json"))):
    put("options_json", os.path.basename(f), open(f, "rb").read())
# `--set` seeds: one per key of the option schema (`pfslam options --json`, written by
# scripts/fuzz-corpus as writers/options.json) at its default, and one preset with every
# key at its default. Without the CLI, a few keys known to be in the schema; when the
# schema is there, a seed key missing from it is an error (the schema changed).
fixed_keys = {"filter.particles": 100, "rbpf.searchHalfCells": 2, "mapping.resolution": 0.05}
schema_file = os.path.join(writers, "options.json") if writers else ""
if schema_file and os.path.exists(schema_file):
    schema = {o["key"]: o.get("default") for o in json.load(open(schema_file))}
    stale = sorted(k for k in fixed_keys if k not in schema)
    if stale:
        sys.exit("fuzz_corpus.py: seed keys not in `pfslam options --json`: " + ", ".join(stale))
else:
    schema = fixed_keys
preset = {}
for i, (key, default) in enumerate(sorted(schema.items())):
    value = json.dumps(default)
    put("options_json", "set_%03d.txt" % i, "%s=%s\n" % (key, value))
    node = preset
    *parents, leaf = key.split(".")
    for p in parents:
        node = node.setdefault(p, {})
    node[leaf] = default
put("options_json", "all_defaults.json", json.dumps(preset, indent=1))
print("fuzz-corpus: %d targets in %s" % (len(os.listdir(out)), out))
