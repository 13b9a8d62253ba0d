#!/usr/bin/env python3
"""Writes the hand-made glTF fixtures of tests/scene/gltf_*_test.cpp into tests/data/gltf/.

Each fixture exercises one loader feature with a triangle or two whose values the test knows
exactly. The output is checked in; run this script (Python 3, standard library only) only to
regenerate it:

    python3 tests/data/make_fixtures.py
"""

import base64
import json
import math
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gltf")

# glTF enums.
BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, UNSIGNED_INT, FLOAT = 5120, 5121, 5122, 5123, 5125, 5126
POINTS, LINES, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 0, 1, 4, 5, 6
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
NEAREST, LINEAR = 9728, 9729
CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT = 33071, 33648, 10497

FORMATS = {BYTE: "b", UNSIGNED_BYTE: "B", SHORT: "h", UNSIGNED_SHORT: "H", UNSIGNED_INT: "I",
           FLOAT: "f"}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def pad4(data, fill=b"\0"):
    return data + fill * (-len(data) % 4)


def pack(ctype, values):
    return struct.pack("<%d%s" % (len(values), FORMATS[ctype]), *values)


def flat(rows):
    return [c for row in rows for c in row]


class Gltf:
    """A glTF document under construction with one binary buffer."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "glint make_fixtures.py"}}
        self.bin = b""

    def add(self, key, item):
        """Appends item to the top-level array `key`; returns its index."""
        self.doc.setdefault(key, []).append(item)
        return len(self.doc[key]) - 1

    def view(self, data, stride=None, target=None):
        """A bufferView over `data`, placed at the next 4-byte boundary of the buffer."""
        self.bin = pad4(self.bin)
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride is not None:
            v["byteStride"] = stride
        if target is not None:
            v["target"] = target
        self.bin += data
        return self.add("bufferViews", v)

    def accessor(self, view, ctype, count, type_, offset=0, normalized=False, bounds=None):
        a = {"componentType": ctype, "count": count, "type": type_}
        if view is not None:
            a["bufferView"] = view
        if offset:
            a["byteOffset"] = offset
        if normalized:
            a["normalized"] = True
        if bounds is not None:
            rows = bounds
            a["min"] = [min(r[i] for r in rows) for i in range(len(rows[0]))]
            a["max"] = [max(r[i] for r in rows) for i in range(len(rows[0]))]
        return self.add("accessors", a)

    def data(self, ctype, type_, rows, target=ARRAY_BUFFER, normalized=False):
        """A tightly packed accessor over its own bufferView; POSITION-like rows get min/max."""
        comps = COMPONENTS[type_]
        values = flat(rows) if comps > 1 else list(rows)
        view = self.view(pack(ctype, values), target=target)
        bounds = rows if (type_ == "VEC3" and ctype == FLOAT) else None
        return self.accessor(view, ctype, len(values) // comps, type_, normalized=normalized,
                             bounds=bounds)

    def positions(self, rows):
        return self.data(FLOAT, "VEC3", rows)

    def indices(self, ctype, values):
        return self.data(ctype, "SCALAR", values, target=ELEMENT_ARRAY_BUFFER)

    def mesh(self, primitives, name=None):
        m = {"primitives": primitives}
        if name:
            m["name"] = name
        return self.add("meshes", m)

    def node(self, **fields):
        return self.add("nodes", fields)

    def scene(self, nodes):
        self.doc["scenes"] = [{"nodes": nodes}]
        self.doc["scene"] = 0

    def finish_buffer(self, uri):
        self.bin = pad4(self.bin)
        buf = {"byteLength": len(self.bin)}
        if uri is not None:
            buf["uri"] = uri
        self.doc["buffers"] = [buf]

    def write_datauri(self, name):
        self.bin = pad4(self.bin)  # Before encoding, so that byteLength matches the data.
        self.finish_buffer("data:application/octet-stream;base64," +
                           base64.b64encode(self.bin).decode("ascii"))
        write_json(name, self.doc)

    def write_external(self, name, write_bin=True):
        """Writes `name` and, beside it, the buffer as <stem>.bin (unless write_bin is False)."""
        bin_name = os.path.splitext(os.path.basename(name))[0] + ".bin"
        self.finish_buffer(bin_name)
        write_json(name, self.doc)
        if write_bin:
            write_bytes(os.path.join(os.path.dirname(name), bin_name), self.bin)

    def glb_chunks(self):
        """The JSON and BIN chunk payloads of this document as a .glb, each padded."""
        self.finish_buffer(None)
        js = pad4(json.dumps(self.doc, separators=(",", ":")).encode("utf-8"), b" ")
        return js, pad4(self.bin)

    def write_glb(self, name):
        write_bytes(name, glb(*self.glb_chunks()))


JSON_CHUNK, BIN_CHUNK = 0x4E4F534A, 0x004E4942


def glb(js, bn, magic=b"glTF", json_length=None, bin_length=None):
    """A GLB container: 12-byte header, then the JSON and BIN chunks. The magic and the chunk
    length fields can be overridden to make broken files; the header's total length stays true."""
    chunks = (struct.pack("<II", len(js) if json_length is None else json_length, JSON_CHUNK) +
              js +
              struct.pack("<II", len(bn) if bin_length is None else bin_length, BIN_CHUNK) + bn)
    return struct.pack("<4sII", magic, 2, 12 + len(chunks)) + chunks


def to_json(value, depth=0):
    """JSON with one key per line but arrays of numbers and strings kept on one line."""
    pad, inner = "  " * depth, "  " * (depth + 1)
    if isinstance(value, dict) and value:
        items = [inner + json.dumps(k) + ": " + to_json(v, depth + 1) for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value):
        return "[\n" + ",\n".join(inner + to_json(v, depth + 1) for v in value) + "\n" + pad + "]"
    if isinstance(value, list):
        return "[" + ", ".join(json.dumps(v) for v in value) + "]"
    return json.dumps(value)


def write_json(name, doc):
    with open(os.path.join(OUT, name), "w", encoding="utf-8") as f:
        f.write(to_json(doc) + "\n")


def write_text(name, text):
    with open(os.path.join(OUT, name), "w", encoding="utf-8") as f:
        f.write(text)


def write_bytes(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_chunk(kind, payload):
    return (struct.pack(">I", len(payload)) + kind + payload +
            struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF))


def png_header(width, height):
    """The IHDR chunk of an 8-bit RGBA image."""
    return png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))


def png_bytes(width, height, rgba_rows):
    """An 8-bit RGBA PNG with no gAMA/sRGB chunks; rgba_rows[y][x] = (r, g, b, a), row 0 on top."""
    raw = b"".join(b"\0" + bytes(flat(row)) for row in rgba_rows)
    return (PNG_SIGNATURE + png_header(width, height) +
            png_chunk(b"IDAT", zlib.compress(raw, 9)) + png_chunk(b"IEND", b""))


def write_png(name, width, height, rgba_rows):
    write_bytes(name, png_bytes(width, height, rgba_rows))


def quat(axis, degrees):
    """glTF quaternion (x, y, z, w) for a rotation about a unit axis."""
    h = math.radians(degrees) / 2
    s = math.sin(h)
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(h)]


TRI = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
UP = [[0, 0, 1]] * 3


def unit_triangle(g, with_normals=True):
    """A primitive for the triangle (0,0,0) (1,0,0) (0,1,0), facing +Z."""
    attrs = {"POSITION": g.positions(TRI)}
    if with_normals:
        attrs["NORMAL"] = g.data(FLOAT, "VEC3", UP)
    return {"attributes": attrs}


# --- Fixtures -----------------------------------------------------------------------------------


def triangle_datauri():
    g = Gltf()
    prim = {"attributes": {"POSITION": g.positions(TRI), "NORMAL": g.data(FLOAT, "VEC3", UP)},
            "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2])}
    g.mesh([prim], "triangle")
    g.scene([g.node(mesh=0, name="triangle")])
    g.write_datauri("triangle_datauri.gltf")


def external_buffer():
    g = Gltf()
    idx = g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])
    pos = g.positions([[-1, -1, 0.5], [1, -1, 0.5], [1, 1, 0.5], [-1, 1, 0.5]])
    nrm = g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx}], "quad")
    g.scene([g.node(mesh=0)])
    g.write_external("external_buffer.gltf")


def no_indices():
    g = Gltf()
    rows = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [3, 0, 0], [2, 1, 0]]
    g.mesh([{"attributes": {"POSITION": g.positions(rows),
                            "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 6)},
             "mode": TRIANGLES}])
    g.scene([g.node(mesh=0)])
    g.write_datauri("no_indices.gltf")


QUAD = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
PERMUTED = [3, 0, 1, 1, 2, 3]  # Two CCW triangles of QUAD, not starting at 0.


def indexed_quad(name, ctype):
    g = Gltf()
    prim = {"attributes": {"POSITION": g.positions(QUAD),
                           "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)},
            "indices": g.indices(ctype, PERMUTED)}
    g.mesh([prim])
    g.scene([g.node(mesh=0)])
    g.write_datauri(name)


def strip():
    # Zig-zag along x, all CCW seen from +Z once the odd triangle is flipped as glTF 3.7.2.1 says.
    g = Gltf()
    rows = [[0, 1, 0], [0, 0, 0], [1, 1, 0], [1, 0, 0], [2, 1, 0]]
    g.mesh([{"attributes": {"POSITION": g.positions(rows),
                            "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 5)},
             "mode": TRIANGLE_STRIP}])
    g.scene([g.node(mesh=0)])
    g.write_datauri("strip.gltf")


def fan():
    g = Gltf()
    rows = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [-1, 1, 0]]
    g.mesh([{"attributes": {"POSITION": g.positions(rows),
                            "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 5)},
             "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 3, 4]), "mode": TRIANGLE_FAN}])
    g.scene([g.node(mesh=0)])
    g.write_datauri("fan.gltf")


def interleaved_stride():
    # Indices first (so the interleaved view has a nonzero byteOffset), then one view of
    # 16 junk bytes followed by 3 x (POSITION 12 + NORMAL 12 + TEXCOORD_0 8) = 32-byte records.
    g = Gltf()
    idx = g.indices(UNSIGNED_SHORT, [0, 1, 2])
    pos = [[0, 0, 0], [2, 0, 0], [0, 2, 0]]
    nrm = [[0.6, 0, 0.8], [0, 0.6, 0.8], [0, 0, 1]]
    uv = [[0.25, 0.5], [0.75, 0.5], [0.25, 1.0]]
    data = pack(FLOAT, [99.0, -99.0, 99.0, -99.0])
    for p, n, t in zip(pos, nrm, uv):
        data += pack(FLOAT, p + n + t)
    view = g.view(data, stride=32, target=ARRAY_BUFFER)
    attrs = {"POSITION": g.accessor(view, FLOAT, 3, "VEC3", offset=16, bounds=pos),
             "NORMAL": g.accessor(view, FLOAT, 3, "VEC3", offset=28),
             "TEXCOORD_0": g.accessor(view, FLOAT, 3, "VEC2", offset=40)}
    g.mesh([{"attributes": attrs, "indices": idx}])
    g.scene([g.node(mesh=0)])
    g.write_datauri("interleaved_stride.gltf")


def normalized_attrs():
    g = Gltf()
    # Primitive 0: TEXCOORD_0 as normalized u8 (padded to a 4-byte stride), COLOR_0 u8 VEC4.
    uv8 = g.view(b"".join(bytes(t) + b"\0\0" for t in [[0, 255], [255, 0], [51, 102]]), stride=4,
                 target=ARRAY_BUFFER)
    p0 = {"attributes": {
        "POSITION": g.positions(TRI),
        "NORMAL": g.data(FLOAT, "VEC3", UP),
        "TEXCOORD_0": g.accessor(uv8, UNSIGNED_BYTE, 3, "VEC2", normalized=True),
        "COLOR_0": g.data(UNSIGNED_BYTE, "VEC4", [[255, 0, 0, 255], [0, 255, 0, 128],
                                                  [0, 0, 255, 0]], normalized=True)}}
    # Primitive 1: TEXCOORD_0 as normalized u16, COLOR_0 float VEC3 (alpha becomes 1).
    p1 = {"attributes": {
        "POSITION": g.positions([[2, 0, 0], [3, 0, 0], [2, 1, 0]]),
        "NORMAL": g.data(FLOAT, "VEC3", UP),
        "TEXCOORD_0": g.data(UNSIGNED_SHORT, "VEC2", [[0, 65535], [65535, 0], [13107, 32768]],
                             normalized=True),
        "COLOR_0": g.data(FLOAT, "VEC3", [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6], [0.7, 0.8, 0.9]])}}
    g.mesh([p0, p1])
    g.scene([g.node(mesh=0)])
    g.write_datauri("normalized_attrs.gltf")


def sparse():
    g = Gltf()
    # Primitive 0: a base quad with vertices 1 and 3 replaced through u16 sparse indices.
    base = g.view(pack(FLOAT, flat(QUAD)), target=ARRAY_BUFFER)
    final0 = [[0, 0, 0], [2, 0, 0], [1, 1, 0], [0, 3, 0]]
    a0 = g.accessor(base, FLOAT, 4, "VEC3", bounds=final0)
    g.doc["accessors"][a0]["sparse"] = {
        "count": 2,
        "indices": {"bufferView": g.view(pack(UNSIGNED_SHORT, [1, 3])),
                    "componentType": UNSIGNED_SHORT},
        "values": {"bufferView": g.view(pack(FLOAT, [2, 0, 0, 0, 3, 0]))}}
    p0 = {"attributes": {"POSITION": a0, "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)},
          "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])}
    # Primitive 1: no bufferView (all zeros) with vertices 1 and 2 set through u8 sparse indices.
    final1 = [[0, 0, 0], [4, 0, 0], [0, 4, 0]]
    a1 = g.accessor(None, FLOAT, 3, "VEC3", bounds=final1)
    g.doc["accessors"][a1]["sparse"] = {
        "count": 2,
        "indices": {"bufferView": g.view(pack(UNSIGNED_BYTE, [1, 2])),
                    "componentType": UNSIGNED_BYTE},
        "values": {"bufferView": g.view(pack(FLOAT, [4, 0, 0, 0, 4, 0]))}}
    p1 = {"attributes": {"POSITION": a1, "NORMAL": g.data(FLOAT, "VEC3", UP)}}
    g.mesh([p0, p1])
    g.scene([g.node(mesh=0)])
    g.write_datauri("sparse.gltf")


def matrix_vs_trs():
    # Node 0 (matrix) and node 1 (TRS) both are T(1,2,3) * Rz(90) * S(2,3,1). Node 2 scales by 2
    # and moves by (10,0,0); its child node 3 moves by (0,1,0) and turns 90 degrees about X.
    g = Gltf()
    g.mesh([unit_triangle(g)], "shared")
    matrix = [0, 2, 0, 0, -3, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]  # Column-major.
    g.node(name="by_matrix", mesh=0, matrix=matrix)
    g.node(name="by_trs", mesh=0, translation=[1, 2, 3], rotation=quat([0, 0, 1], 90),
           scale=[2, 3, 1])
    g.node(name="parent", children=[3], translation=[10, 0, 0], scale=[2, 2, 2])
    g.node(name="child", mesh=0, translation=[0, 1, 0], rotation=quat([1, 0, 0], 90))
    g.scene([0, 1, 2])
    g.write_datauri("matrix_vs_trs.gltf")


def gpu_instancing():
    # EXT_mesh_gpu_instancing: the unit triangle drawn three times by node 0, under a parent that
    # moves by (0,0,5): at T(1,0,0); at Rz(90) (ROTATION as normalized shorts, as gltf-transform
    # quantizes it); at S(2,2,2) T(0,3,0). Node 1 draws the same mesh once, plainly.
    g = Gltf()
    g.mesh([unit_triangle(g)], "shared")
    t = g.data(FLOAT, "VEC3", [[1, 0, 0], [0, 0, 0], [0, 3, 0]])
    q = [[0, 0, 0, 1], quat([0, 0, 1], 90), [0, 0, 0, 1]]
    r = g.data(SHORT, "VEC4", [[round(c * 32767) for c in row] for row in q], normalized=True)
    s = g.data(FLOAT, "VEC3", [[1, 1, 1], [1, 1, 1], [2, 2, 2]])
    ext = {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": t, "ROTATION": r,
                                                        "SCALE": s}}}
    g.node(name="instanced", mesh=0, extensions=ext)
    g.node(name="plain", mesh=0, translation=[0, 0, -5])
    g.node(name="parent", children=[0], translation=[0, 0, 5])
    g.scene([2, 1])
    g.doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing", "KHR_mesh_quantization"]
    g.doc["extensionsRequired"] = ["KHR_mesh_quantization"]
    g.write_datauri("gpu_instancing.gltf")

    # Three instances, of which the second has a NaN translation and the third an infinite
    # scale: only the first can be drawn.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    def vec3s(rows):  # Without min/max, which JSON cannot hold for NaN.
        return g.accessor(g.view(pack(FLOAT, flat(rows))), FLOAT, len(rows), "VEC3")

    t = vec3s([[1, 0, 0], [math.nan, 0, 0], [2, 0, 0]])
    s = vec3s([[1, 1, 1], [1, 1, 1], [1, math.inf, 1]])
    g.node(mesh=0, extensions={"EXT_mesh_gpu_instancing": {"attributes": {
        "TRANSLATION": t, "SCALE": s}}})
    g.scene([0])
    g.doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    g.write_datauri("instancing_non_finite.gltf")


def mirrored():
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="mirror_x", mesh=0, scale=[-1, 1, 1])
    g.node(name="mirror_z", mesh=0, scale=[1, 1, -1])
    g.node(name="turned", mesh=0, scale=[-1, -1, 1])  # A half turn, not a mirror.
    # A triangle in the plane x + z = 1 (normal (1,0,1)/sqrt 2), mirrored and stretched in x:
    # only the inverse transpose keeps its normal perpendicular.
    tilted = [[1, 0, 0], [1, 1, 0], [0, 0, 1]]
    g.mesh([{"attributes": {"POSITION": g.positions(tilted),
                            "NORMAL": g.data(FLOAT, "VEC3", [[0.5 ** 0.5, 0, 0.5 ** 0.5]] * 3)}}])
    g.node(name="stretched_mirror", mesh=1, scale=[-2, 1, 1])
    g.scene([0, 1, 2, 3])
    g.write_datauri("mirrored.gltf")


def no_normals():
    # A non-planar quad (corner 3 lifted), scaled non-uniformly by its node so that the flat
    # normals differ from those computed in the mesh's own space.
    g = Gltf()
    rows = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]]
    uv = [[0, 0], [1, 0], [1, 1], [0, 1]]
    g.mesh([{"attributes": {"POSITION": g.positions(rows),
                            "TEXCOORD_0": g.data(FLOAT, "VEC2", uv)},
             "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])}])
    g.scene([g.node(mesh=0, scale=[1, 1, 2])])
    g.write_datauri("no_normals.gltf")


def points_lines():
    g = Gltf()
    pos = g.positions(TRI)
    g.mesh([{"attributes": {"POSITION": pos}, "mode": POINTS},
            {"attributes": {"POSITION": pos}, "mode": LINES,
             "indices": g.indices(UNSIGNED_SHORT, [0, 1, 1, 2])},
            {"attributes": {"POSITION": pos}, "mode": TRIANGLES}], "mixed")
    g.scene([g.node(mesh=0)])
    g.write_datauri("points_lines.gltf")


def cameras():
    # DFS order is ortho_cam (node 3, depth 2) before persp_cam (node 1, depth 1): node 0 lists
    # its children as [2, 1]. Breadth-first order would differ.
    g = Gltf()
    g.doc["cameras"] = [
        {"name": "persp", "type": "perspective",
         "perspective": {"yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1, "zfar": 100}},
        {"name": "ortho", "type": "orthographic",
         "orthographic": {"xmag": 2, "ymag": 1.5, "znear": 0.1, "zfar": 100}},
        {"name": "noaspect", "type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1}}]
    g.node(name="rig", children=[2, 1], translation=[0, 0, 5], scale=[2, 2, 2])
    g.node(name="persp_cam", camera=0, translation=[1, 0, 0])
    g.node(name="group", children=[3], translation=[0, 0, -1])
    g.node(name="ortho_cam", camera=1, translation=[0, 1, 0], rotation=quat([0, 1, 0], 90))
    g.node(camera=2, translation=[0, 0, 10])  # Unnamed: takes the camera's name.
    g.scene([0, 4])
    write_json("cameras.gltf", g.doc)


def lights():
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "bulb", "type": "point", "color": [1, 0.5, 0.25], "intensity": 10, "range": 5},
        {"name": "spot", "type": "spot", "intensity": 20,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        {"name": "sun", "type": "directional", "color": [0.9, 0.9, 1], "intensity": 3}]}}

    def light(i):
        return {"KHR_lights_punctual": {"light": i}}

    g.node(name="bulb_node", translation=[1, 2, 3], extensions=light(0))
    g.node(name="spot_parent", children=[2], translation=[0, 5, 0], scale=[3, 3, 3])
    g.node(name="spot_node", translation=[1, 0, 0], rotation=quat([1, 0, 0], 90),
           extensions=light(1))
    g.node(name="sun_node", rotation=quat([1, 0, 0], -90), extensions=light(2))
    g.scene([0, 1, 3])
    write_json("lights.gltf", g.doc)


def materials():
    # 2x2 RGBA texture; colour channels are sRGB-encoded, alpha is linear.
    write_png("materials_2x2.png", 2, 2,
              [[(128, 0, 255, 255), (255, 128, 0, 255)], [(0, 0, 0, 128), (64, 191, 32, 255)]])
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_emissive_strength"]
    g.doc["images"] = [{"uri": "materials_2x2.png"}]
    g.doc["samplers"] = [{"wrapS": CLAMP_TO_EDGE, "wrapT": MIRRORED_REPEAT, "magFilter": NEAREST,
                          "minFilter": LINEAR}]
    g.doc["textures"] = [{"sampler": 0, "source": 0}]
    g.doc["materials"] = [
        {"name": "masked", "doubleSided": True, "alphaMode": "MASK", "alphaCutoff": 0.3,
         "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 0.75], "metallicFactor": 0.25,
                                  "roughnessFactor": 0.625,
                                  "baseColorTexture": {"index": 0, "texCoord": 1}}},
        {"name": "glow", "alphaMode": "BLEND", "emissiveFactor": [1, 0.5, 0],
         "emissiveTexture": {"index": 0},
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}]
    uv0 = g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])
    uv1 = g.data(FLOAT, "VEC2", [[0.5, 0.5], [0.75, 0.5], [0.5, 0.75]])
    p0 = {"attributes": {"POSITION": g.positions(TRI), "TEXCOORD_0": uv0, "TEXCOORD_1": uv1},
          "material": 0}
    p1 = {"attributes": {"POSITION": g.positions([[2, 0, 0], [3, 0, 0], [2, 1, 0]]),
                         "TEXCOORD_0": uv0}, "material": 1}
    p2 = {"attributes": {"POSITION": g.positions([[4, 0, 0], [5, 0, 0], [4, 1, 0]])}}
    g.mesh([p0, p1, p2])
    g.scene([g.node(mesh=0)])
    g.write_datauri("materials.gltf")


def texture_order():
    """Five images met out of order by three materials: one read both as colour and as data, one
    file that is missing and one that does not decode. The scene's images follow the order the
    materials meet them (and so their warnings), whatever decodes them ahead."""
    def uri(rgba):
        png = png_bytes(1, 1, [[rgba]])
        return "data:image/png;base64," + base64.b64encode(png).decode()

    g = Gltf()
    g.doc["images"] = [{"uri": uri((200, 0, 0, 255))}, {"uri": uri((0, 200, 0, 255))},
                       {"uri": uri((0, 0, 200, 255))}, {"uri": "texture_order_missing.png"},
                       {"uri": "data:image/png;base64," +
                        base64.b64encode(PNG_SIGNATURE + b"not a png").decode()}]
    g.doc["textures"] = [{"source": i} for i in range(5)]
    g.doc["materials"] = [
        {"name": "blue twice", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 2}, "metallicRoughnessTexture": {"index": 2}}},
        {"name": "missing, then red", "pbrMetallicRoughness": {"baseColorTexture": {"index": 3}},
         "emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0}},
        {"name": "corrupt, then green", "normalTexture": {"index": 4},
         "occlusionTexture": {"index": 1}}]
    uv = g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])
    prims = [{"attributes": {"POSITION": g.positions([[2 * i, 0, 0], [2 * i + 1, 0, 0],
                                                      [2 * i, 1, 0]]), "TEXCOORD_0": uv},
              "material": i} for i in range(3)]
    g.mesh(prims)
    g.scene([g.node(mesh=0)])
    g.write_datauri("texture_order.gltf")


LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST = 9987, 9984, 9985


def material_extensions():
    # One 2x2 RGBA image read as data by every slot but specularColorTexture (sRGB): R =
    # occlusion and transmission, G = roughness, B = metallic, A = specular.
    write_png("material_ext_2x2.png", 2, 2,
              [[(51, 102, 153, 204), (255, 255, 255, 255)], [(0, 0, 0, 0), (128, 128, 128, 128)]])
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_ior", "KHR_materials_specular",
                               "KHR_materials_transmission", "KHR_materials_volume",
                               "EXT_glint_unknown", "KHR_materials_ior"]
    g.doc["extensionsRequired"] = ["KHR_materials_transmission"]
    g.doc["images"] = [{"uri": "material_ext_2x2.png"}]
    # Samplers: no minFilter (trilinear), each mipmap mode, and the two without mipmaps.
    g.doc["samplers"] = [{"magFilter": NEAREST}, {"minFilter": NEAREST},
                         {"minFilter": LINEAR}, {"minFilter": NEAREST_MIPMAP_NEAREST},
                         {"minFilter": LINEAR_MIPMAP_NEAREST}, {"minFilter": LINEAR_MIPMAP_LINEAR}]
    g.doc["textures"] = [{"sampler": i, "source": 0} for i in range(6)]

    def tex(i, **extra):
        return dict({"index": i}, **extra)

    g.doc["materials"] = [
        {"name": "everything",
         "pbrMetallicRoughness": {"metallicFactor": 0.5, "roughnessFactor": 0.8,
                                  "metallicRoughnessTexture": tex(0)},
         "normalTexture": tex(0, scale=0.5, texCoord=1),
         "occlusionTexture": tex(0, strength=0.25),
         "extensions": {
             "KHR_materials_ior": {"ior": 1.33},
             "KHR_materials_specular": {
                 "specularFactor": 0.5, "specularTexture": tex(0),
                 "specularColorFactor": [1, 0.5, 0.25], "specularColorTexture": tex(0)},
             "KHR_materials_transmission": {"transmissionFactor": 0.75,
                                            "transmissionTexture": tex(0)},
             "KHR_materials_volume": {"thicknessFactor": 0.2, "attenuationDistance": 3,
                                      "attenuationColor": [0.9, 0.8, 0.7]}}},
        {"name": "thin_glass",
         "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                        "KHR_materials_ior": {"ior": 1.5}}},
        {"name": "bad_values",
         "extensions": {"KHR_materials_ior": {"ior": 0.5},
                        "KHR_materials_specular": {"specularFactor": -1},
                        "KHR_materials_volume": "not an object"}},
        {"name": "samplers",
         "pbrMetallicRoughness": {"baseColorTexture": tex(1)},
         "emissiveFactor": [1, 1, 1], "emissiveTexture": tex(2),
         "normalTexture": tex(3), "occlusionTexture": tex(4),
         "extensions": {"KHR_materials_transmission": {"transmissionTexture": tex(5)}}}]
    uv0 = g.data(FLOAT, "VEC2", [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75]])
    uv1 = g.data(FLOAT, "VEC2", [[0.75, 0.75]] * 3)
    prims = []
    for m in range(4):
        rows = [[2 * m, 0, 0], [2 * m + 1, 0, 0], [2 * m, 1, 0]]
        prims.append({"attributes": {"POSITION": g.positions(rows),
                                     "NORMAL": g.data(FLOAT, "VEC3", UP),
                                     "TEXCOORD_0": uv0, "TEXCOORD_1": uv1}, "material": m})
    g.mesh(prims)
    g.scene([g.node(mesh=0)])
    g.write_datauri("material_extensions.gltf")


def textured_material_document(extension):
    """A document using `extension`, with material_ext_2x2.png as texture 0."""
    g = Gltf()
    g.doc["extensionsUsed"] = [extension]
    g.doc["images"] = [{"uri": "material_ext_2x2.png"}]
    g.doc["textures"] = [{"source": 0}]
    return g


def write_triangle_strip(g, path, normals=False, **shared):
    """One triangle per material of g, side by side (x = 2m), with +Z normals if asked and the
    `shared` attributes (accessor indices, e.g. TEXCOORD_0=uv) on every one, written to path as
    one mesh of one node."""
    prims = []
    for m in range(len(g.doc["materials"])):
        rows = [[2 * m, 0, 0], [2 * m + 1, 0, 0], [2 * m, 1, 0]]
        attributes = {"POSITION": g.positions(rows)}
        if normals:
            attributes["NORMAL"] = g.data(FLOAT, "VEC3", UP)
        prims.append({"attributes": {**attributes, **shared}, "material": m})
    g.mesh(prims)
    g.scene([g.node(mesh=0)])
    g.write_datauri(path)


def write_material_strip(g, path):
    """One triangle per material of g, side by side, with normals and UVs, written to path."""
    prims = []
    for m in range(len(g.doc["materials"])):
        rows = [[2 * m, 0, 0], [2 * m + 1, 0, 0], [2 * m, 1, 0]]
        prims.append({"attributes": {"POSITION": g.positions(rows),
                                     "NORMAL": g.data(FLOAT, "VEC3", UP),
                                     "TEXCOORD_0": g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])},
                      "material": m})
    g.mesh(prims)
    g.scene([g.node(mesh=0)])
    g.write_datauri(path)


def layered_materials():
    # KHR_materials_clearcoat and KHR_materials_sheen on material_ext_2x2.png: every slot reads
    # it as data but sheenColorTexture (sRGB).
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_clearcoat", "KHR_materials_sheen"]
    g.doc["images"] = [{"uri": "material_ext_2x2.png"}]
    g.doc["textures"] = [{"source": 0}]
    tex = {"index": 0}
    g.doc["materials"] = [
        {"name": "coated_velvet",
         "extensions": {
             "KHR_materials_clearcoat": {
                 "clearcoatFactor": 0.75, "clearcoatTexture": tex,
                 "clearcoatRoughnessFactor": 0.25, "clearcoatRoughnessTexture": tex,
                 "clearcoatNormalTexture": {"index": 0, "scale": 0.5}},
             "KHR_materials_sheen": {
                 "sheenColorFactor": [0.5, 0.25, 1], "sheenColorTexture": tex,
                 "sheenRoughnessFactor": 0.5, "sheenRoughnessTexture": tex}}},
        {"name": "out_of_range",
         "extensions": {
             "KHR_materials_clearcoat": {"clearcoatFactor": 2, "clearcoatRoughnessFactor": -0.5},
             "KHR_materials_sheen": {"sheenColorFactor": [1.5, 0.5, -1],
                                     "sheenRoughnessFactor": 3}}},
        {"name": "coat_normal_only",
         "extensions": {"KHR_materials_clearcoat": {"clearcoatFactor": 1,
                                                    "clearcoatNormalTexture": tex}}}]
    uv = g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])
    write_triangle_strip(g, "layered_materials.gltf", normals=True, TEXCOORD_0=uv)

    # KHR_materials_anisotropy: with a (linear) texture, and a clamped strength without one;
    # neither primitive has TANGENT, so both need generated tangents.
    g = textured_material_document("KHR_materials_anisotropy")
    g.doc["materials"] = [
        {"name": "brushed", "extensions": {"KHR_materials_anisotropy": {
            "anisotropyStrength": 0.6, "anisotropyRotation": 1.25,
            "anisotropyTexture": {"index": 0}}}},
        {"name": "too_strong", "extensions": {"KHR_materials_anisotropy": {
            "anisotropyStrength": 2}}}]
    write_material_strip(g, "anisotropy.gltf")

    # KHR_materials_iridescence: every field with (linear) textures, and the defaults with an
    # index below 1, which is replaced by the default with a warning.
    g = textured_material_document("KHR_materials_iridescence")
    g.doc["materials"] = [
        {"name": "oil", "extensions": {"KHR_materials_iridescence": {
            "iridescenceFactor": 0.8, "iridescenceTexture": {"index": 0},
            "iridescenceIor": 1.45, "iridescenceThicknessMinimum": 150,
            "iridescenceThicknessMaximum": 650,
            "iridescenceThicknessTexture": {"index": 0}}}},
        {"name": "thin_air", "extensions": {"KHR_materials_iridescence": {
            "iridescenceFactor": 1, "iridescenceIor": 0.5}}}]
    write_material_strip(g, "iridescence.gltf")

    # A factor that is not a number, and a colour of two channels: errors.
    for name, ext in [("anisotropy_rotation_string.gltf",
                       {"KHR_materials_anisotropy": {"anisotropyRotation": "x"}}),
                      ("iridescence_thickness_string.gltf",
                       {"KHR_materials_iridescence": {"iridescenceThicknessMaximum": "thick"}}),
                      ("clearcoat_factor_string.gltf",
                       {"KHR_materials_clearcoat": {"clearcoatFactor": "0.5"}}),
                      ("sheen_color_length.gltf",
                       {"KHR_materials_sheen": {"sheenColorFactor": [1, 1]}})]:
        g = quad_document()
        g.doc["materials"] = [{"name": "layer", "extensions": ext}]
        g.doc["meshes"][0]["primitives"][0]["material"] = 0
        g.write_datauri(bad(name))


def diffuse_transmission_dispersion():
    # KHR_materials_diffuse_transmission on material_ext_2x2.png (its A read as data, its RGB as
    # sRGB) and KHR_materials_dispersion: full, defaults and clamped diffuse transmission; a
    # dispersion that is valid, negative, past float's range and not a number; and both beside
    # unlit, which excludes them. Corner 0 of each triangle reads texel (0, 0) at its centre.
    dt, disp = "KHR_materials_diffuse_transmission", "KHR_materials_dispersion"
    g = Gltf()
    g.doc["extensionsUsed"] = [dt, disp, "KHR_materials_volume", "KHR_materials_unlit"]
    g.doc["images"] = [{"uri": "material_ext_2x2.png"}]
    g.doc["textures"] = [{"source": 0}]
    tex = {"index": 0}
    g.doc["materials"] = [
        {"name": "leaf",
         "extensions": {dt: {"diffuseTransmissionFactor": 0.75, "diffuseTransmissionTexture": tex,
                             "diffuseTransmissionColorFactor": [1, 0.5, 0.25],
                             "diffuseTransmissionColorTexture": tex}}},
        {"name": "paper", "extensions": {dt: {"diffuseTransmissionFactor": 1}}},
        {"name": "out_of_range",
         "extensions": {dt: {"diffuseTransmissionFactor": 1.5,
                             "diffuseTransmissionColorFactor": [2, 0.5, -1]}}},
        {"name": "prism",
         "extensions": {disp: {"dispersion": 0.5}, "KHR_materials_volume": {"thicknessFactor": 1}}},
        {"name": "negative", "extensions": {disp: {"dispersion": -0.25}}},
        {"name": "huge", "extensions": {disp: {"dispersion": 1e39}}},
        {"name": "word", "extensions": {disp: {"dispersion": "strong"}}},
        {"name": "unlit_translucent",
         "extensions": {"KHR_materials_unlit": {}, dt: {"diffuseTransmissionFactor": 1},
                        disp: {"dispersion": 1}}}]
    uv = g.data(FLOAT, "VEC2", [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75]])
    write_triangle_strip(g, "diffuse_transmission_dispersion.gltf", normals=True, TEXCOORD_0=uv)


def specular_glossiness():
    # KHR_materials_pbrSpecularGlossiness on material_ext_2x2.png, read as sRGB by both slots.
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_pbrSpecularGlossiness", "KHR_materials_ior"]
    g.doc["images"] = [{"uri": "material_ext_2x2.png"}]
    g.doc["textures"] = [{"source": 0}]
    sg = "KHR_materials_pbrSpecularGlossiness"
    g.doc["materials"] = [
        # Its metallic-roughness fallback and KHR_materials_ior give way to the extension.
        {"name": "spec_gloss",
         "pbrMetallicRoughness": {"baseColorFactor": [0, 1, 0, 1], "metallicFactor": 1,
                                  "metallicRoughnessTexture": {"index": 0}},
         "extensions": {
             sg: {"diffuseFactor": [0.5, 0.25, 1, 0.75], "diffuseTexture": {"index": 0},
                  "specularFactor": [1, 0.5, 0.25], "glossinessFactor": 0.75,
                  "specularGlossinessTexture": {"index": 0}},
             "KHR_materials_ior": {"ior": 2}}},
        {"name": "defaults", "extensions": {sg: {}}},
        {"name": "out_of_range",
         "extensions": {sg: {"diffuseFactor": [1, 1, 1, 2], "glossinessFactor": -1}}}]
    uv = g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])
    prims = []
    for m in range(3):
        rows = [[2 * m, 0, 0], [2 * m + 1, 0, 0], [2 * m, 1, 0]]
        prims.append({"attributes": {"POSITION": g.positions(rows), "TEXCOORD_0": uv},
                      "material": m})
    g.mesh(prims)
    g.scene([g.node(mesh=0)])
    g.write_datauri("specular_glossiness.gltf")


def excluded_extensions():
    # Metallic-roughness extensions beside the two models their specifications exclude them from.
    g = Gltf()
    sg, unlit = "KHR_materials_pbrSpecularGlossiness", "KHR_materials_unlit"
    g.doc["extensionsUsed"] = [sg, unlit, "KHR_materials_clearcoat", "KHR_materials_sheen",
                               "KHR_materials_transmission", "KHR_materials_ior"]
    g.doc["materials"] = [
        {"name": "unlit_coated",
         "extensions": {unlit: {}, "KHR_materials_clearcoat": {"clearcoatFactor": 1},
                        "KHR_materials_sheen": {"sheenColorFactor": [1, 1, 1]}}},
        {"name": "spec_gloss_coated",
         "extensions": {sg: {"diffuseFactor": [0.5, 0.5, 0.5, 1]},
                        "KHR_materials_clearcoat": {"clearcoatFactor": 1},
                        "KHR_materials_transmission": {"transmissionFactor": 1}}},
        {"name": "unlit_spec_gloss",
         "extensions": {unlit: {}, sg: {"diffuseFactor": [0.25, 0.5, 1, 1]},
                        "KHR_materials_ior": {"ior": 2}}}]
    write_triangle_strip(g, "excluded_extensions.gltf")


def bad_volumes():
    # KHR_materials_volume values its schema does not allow: a negative and a zero
    # attenuationDistance (it must be > 0), an attenuationColor outside [0, 1], and a valid one.
    g = Gltf()
    vol = "KHR_materials_volume"
    g.doc["extensionsUsed"] = ["KHR_materials_transmission", vol]
    t = {"KHR_materials_transmission": {"transmissionFactor": 1}}
    g.doc["materials"] = [
        {"name": "negative", "extensions": {**t, vol: {"thicknessFactor": 1,
                                                       "attenuationDistance": -2}}},
        {"name": "zero", "extensions": {**t, vol: {"thicknessFactor": 1,
                                                   "attenuationDistance": 0}}},
        {"name": "bright", "extensions": {**t, vol: {"thicknessFactor": 1,
                                                     "attenuationDistance": 1,
                                                     "attenuationColor": [1.5, 0.5, -0.5]}}},
        {"name": "valid", "extensions": {**t, vol: {"thicknessFactor": 1,
                                                    "attenuationDistance": 0.5,
                                                    "attenuationColor": [0.25, 0.5, 1]}}}]
    write_triangle_strip(g, "bad_volumes.gltf")


def variants_document():
    """Variants 'red', 'blue' and an unnamed one over materials 0 'own', 1 'red', 2 'blue'.
    Primitive 0 (material 0): red -> 1, blue and variant 2 -> 2. Primitive 1 (no material): blue
    -> 2 by its first mapping that lists blue, not 1 by its second."""
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_variants"]
    g.doc["extensions"] = {"KHR_materials_variants": {
        # The third has no name (which the extension requires), but a member: tinygltf drops
        # empty objects from arrays.
        "variants": [{"name": "red"}, {"name": "blue"}, {"extras": {"unnamed": True}}]}}
    g.doc["materials"] = [{"name": "own"}, {"name": "red"}, {"name": "blue"}]
    ext = "KHR_materials_variants"
    p0 = {"attributes": {"POSITION": g.positions(TRI)}, "material": 0,
          "extensions": {ext: {"mappings": [{"material": 1, "variants": [0]},
                                            {"material": 2, "variants": [1, 2]}]}}}
    p1 = {"attributes": {"POSITION": g.positions([[2, 0, 0], [3, 0, 0], [2, 1, 0]])},
          "extensions": {ext: {"mappings": [{"material": 2, "variants": [1]},
                                            {"material": 1, "variants": [1]}]}}}
    g.mesh([p0, p1])
    g.scene([g.node(mesh=0)])
    return g


def variants():
    variants_document().write_datauri("variants.gltf")
    # A mapping to a material, and one to a variant, that do not exist.
    g = variants_document()
    g.doc["meshes"][0]["primitives"][1]["extensions"]["KHR_materials_variants"]["mappings"][1][
        "material"] = 5
    g.write_datauri(bad("variant_material_missing.gltf"))
    g = variants_document()
    g.doc["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"][0][
        "variants"] = [0, 3]
    g.write_datauri(bad("variant_index_missing.gltf"))


# Tangent-space normal map texels: tilted towards +X and +Y, and one that points below the
# surface (Z < 0), both 8-bit so that tests can decode them exactly.
NORMAL_TILTED = (204, 166, 230, 255)
NORMAL_BELOW = (255, 128, 0, 255)


def normal_map():
    write_png("normal_tilted_1x1.png", 1, 1, [[NORMAL_TILTED]])
    write_png("normal_below_1x1.png", 1, 1, [[NORMAL_BELOW]])
    g = Gltf()
    g.doc["images"] = [{"uri": "normal_tilted_1x1.png"}, {"uri": "normal_below_1x1.png"}]
    g.doc["textures"] = [{"source": 0}, {"source": 1}]
    g.doc["materials"] = [{"name": "tilted", "normalTexture": {"index": 0, "scale": 0.8}},
                          {"name": "below", "normalTexture": {"index": 1, "scale": 2}},
                          {"name": "set_by_transform", "normalTexture": {
                              "index": 0, "extensions": {"KHR_texture_transform": {"texCoord": 1}}}},
                          {"name": "rotated_map", "normalTexture": {
                              "index": 0, "scale": 0.8, "extensions": {"KHR_texture_transform": {
                                  "rotation": math.pi / 2}}}}]
    g.doc["extensionsUsed"] = ["KHR_texture_transform"]
    # The unit quad facing +Z, its image upright: u along +X, v running down (-Y).
    uv = [[0, 1], [1, 1], [1, 0], [0, 0]]
    idx = g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])
    pos = g.positions(QUAD)
    nrm = g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)
    tc = g.data(FLOAT, "VEC2", uv)
    # Mesh 0: tangents generated. Mesh 1: TANGENT along +Y with w = +1, so the bitangent is -X.
    # Mesh 2: no normals (flat, and generated tangents). Mesh 3: the texel below the surface.
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": tc}, "indices": idx,
             "material": 0}], "generated")
    tan = g.data(FLOAT, "VEC4", [[0, 1, 0, 1]] * 4)
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": tc, "TANGENT": tan},
             "indices": idx, "material": 0}], "given")
    g.mesh([{"attributes": {"POSITION": pos, "TEXCOORD_0": tc}, "indices": idx, "material": 0}],
           "flat")
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": tc}, "indices": idx,
             "material": 1}], "below")
    # Mesh 4: TEXCOORD_0 all zero, the upright UVs in TEXCOORD_1, which only the transform names.
    zero = g.data(FLOAT, "VEC2", [[0, 0]] * 4)
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": zero, "TEXCOORD_1": tc},
             "indices": idx, "material": 2}], "set_by_transform")
    # Mesh 5: the normal map's UVs turned a quarter by KHR_texture_transform.
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": tc}, "indices": idx,
             "material": 3}], "rotated_map")
    nodes = [g.node(name="plain", mesh=0),
             g.node(name="rotated", mesh=0, translation=[5, 0, 0], rotation=quat([0, 0, 1], 90)),
             g.node(name="mirrored", mesh=0, translation=[10, 0, 0], scale=[-1, 1, 1]),
             g.node(name="given", mesh=1, translation=[0, 5, 0]),
             g.node(name="given_mirrored", mesh=1, translation=[5, 5, 0], scale=[1, -1, 1]),
             g.node(name="flat_stretched", mesh=2, translation=[0, 10, 0], scale=[2, 1, 1]),
             g.node(name="below", mesh=3, translation=[0, 15, 0]),
             g.node(name="set_by_transform", mesh=4, translation=[0, 20, 0]),
             g.node(name="rotated_map", mesh=5, translation=[0, 25, 0])]
    g.scene(nodes)
    g.write_datauri("normal_map.gltf")


def checker():
    # 8x8 one-texel black and white checks on the unit quad (uv 0..1): 8 texels per world unit.
    # Texture 0 has default filtering (trilinear), texture 1 minFilter LINEAR (no mipmaps).
    write_png("checker_8x8.png", 8, 8,
              [[(255, 255, 255, 255) if (x + y) % 2 else (0, 0, 0, 255) for x in range(8)]
               for y in range(8)])
    g = Gltf()
    g.doc["images"] = [{"uri": "checker_8x8.png"}]
    g.doc["samplers"] = [{"magFilter": NEAREST}, {"magFilter": NEAREST, "minFilter": LINEAR}]
    g.doc["textures"] = [{"sampler": 0, "source": 0}, {"sampler": 1, "source": 0}]
    g.doc["materials"] = [{"name": "mipmapped",
                           "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
                          {"name": "level0_only",
                           "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}]
    prim = quad_primitive(g, with_uv=True)
    g.mesh([dict(prim, material=0), dict(prim, material=1)])
    g.scene([g.node(mesh=0)])
    g.write_datauri("checker.gltf")


def scene_select():
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="in_scene_0", mesh=0)
    g.node(name="in_scene_1_a", mesh=0, translation=[10, 0, 0])
    g.node(name="in_scene_1_b", mesh=0, translation=[20, 0, 0])
    g.doc["scenes"] = [{"name": "first", "nodes": [0]}, {"name": "second", "nodes": [1, 2]}]
    g.doc["scene"] = 1
    g.write_datauri("scene_select.gltf")


def mesh_glb():
    g = Gltf()
    pos = g.positions([[0, 0, -1], [2, 0, -1], [2, 1, -1], [0, 1, -1]])
    nrm = g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)
    idx = g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])
    g.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx}], "glb_quad")
    g.scene([g.node(mesh=0)])
    g.write_glb("mesh.glb")


# --- Broken files (bad/): each must make load_gltf throw glint::Error ---------------------------


def errors():
    write_text(bad("invalid_json.gltf"), '{"asset": {"version": "2.0"}, "nodes": [\n')

    # Index 3 into a 3-vertex triangle.
    g = Gltf()
    prim = unit_triangle(g)
    prim["indices"] = g.indices(UNSIGNED_SHORT, [0, 1, 3])
    g.mesh([prim])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("index_out_of_range.gltf"))

    # POSITION claims 4 vertices in a bufferView holding 3.
    g = Gltf()
    prim = unit_triangle(g, with_normals=False)
    g.doc["accessors"][prim["attributes"]["POSITION"]]["count"] = 4
    g.mesh([prim])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("accessor_range.gltf"))

    # An 8-byte stride under 12-byte VEC3 float positions.
    g = Gltf()
    view = g.view(pack(FLOAT, flat(TRI) + [0] * 3), stride=8, target=ARRAY_BUFFER)
    g.mesh([{"attributes": {"POSITION": g.accessor(view, FLOAT, 3, "VEC3", bounds=TRI)}}])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("position_stride_too_small.gltf"))

    # Node 0 -> node 1 -> node 0.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="a", mesh=0, children=[1])
    g.node(name="b", children=[0])
    g.scene([0])
    g.write_datauri(bad("cycle.gltf"))

    # EXT_mesh_gpu_instancing with attributes of different counts, and with a zero rotation.
    for name, rotations in (("instancing_counts_differ.gltf", [[0, 0, 0, 1]]),
                            ("instancing_zero_rotation.gltf", [[0, 0, 0, 1], [0, 0, 0, 0]])):
        g = Gltf()
        g.mesh([unit_triangle(g)])
        t = g.data(FLOAT, "VEC3", [[0, 0, 0], [1, 0, 0]])
        r = g.data(FLOAT, "VEC4", rotations)
        g.node(mesh=0, extensions={"EXT_mesh_gpu_instancing": {
            "attributes": {"TRANSLATION": t, "ROTATION": r}}})
        g.scene([0])
        g.doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
        g.write_datauri(bad(name))

    # 2^20 instances (a TRANSLATION accessor of zeros, which takes no bytes) of a mesh of 12288
    # vertices: 12,884,901,888 vertices from a file of a few hundred bytes, stored once.
    g = Gltf()
    g.view(bytes(4))  # The buffer may not be empty.
    pos = g.accessor(None, FLOAT, 12288, "VEC3", bounds=[[0, 0, 0]])
    g.mesh([{"attributes": {"POSITION": pos}}])
    t = g.accessor(None, FLOAT, 1 << 20, "VEC3")
    g.node(mesh=0, extensions={"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": t}}})
    g.scene([0])
    g.doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    g.write_datauri("instancing_million_copies.gltf")

    # The same mesh instanced 12288 times (its own positions as translations): 151 million
    # vertices, about 11 GiB flattened (found by the fuzzer, which has 2 GiB), one mesh stored.
    g.doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"] = pos
    g.write_datauri("instancing_huge_scene.gltf")

    # That mesh drawn by 1024 plain nodes, which glint flattens: 12.6 million vertices, 960 MiB.
    g = Gltf()
    g.view(bytes(4))
    pos = g.accessor(None, FLOAT, 12288, "VEC3", bounds=[[0, 0, 0]])
    g.mesh([{"attributes": {"POSITION": pos}}])
    g.scene([g.node(mesh=0) for _ in range(1024)])
    g.write_datauri(bad("shared_mesh_huge_scene.gltf"))

    # A required extension glint does not implement (an archived one it never will).
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.scene([g.node(mesh=0)])
    g.doc["extensionsUsed"] = ["KHR_techniques_webgl"]
    g.doc["extensionsRequired"] = ["KHR_techniques_webgl"]
    g.write_datauri(bad("required_extension.gltf"))

    # A perspective camera with a zero field of view.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}}]
    g.node(mesh=0)
    g.node(name="broken_cam", camera=0)
    g.scene([0, 1])
    g.write_datauri(bad("camera_yfov_zero.gltf"))


# A column of two quads up +Y (x = 0 and 1 at y = 0, 1, 2), bent by a skin of two joints: joint 0
# at the origin, joint 1 at (0,1,0) turned 90 degrees about Z, bound at (0,1,0). Row y=0 follows
# joint 0, row y=2 joint 1, row y=1 half each. Normals point +X so that the bend turns them.
SKIN_COLUMN = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 2, 0], [1, 2, 0]]
SKIN_COLUMN_INDICES = [0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4]


def mat4_accessor(g, matrices):
    """A MAT4 float accessor over column-major matrices."""
    return g.accessor(g.view(pack(FLOAT, flat(matrices))), FLOAT, len(matrices), "MAT4")


def translation_matrix(x, y, z):
    return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1]


def skinned_document(weight_attributes, inverse_bind=True, joint1_scale=None):
    """The column and its two-joint skin; the mesh node moves by (100,0,0), which glTF ignores
    for a skinned mesh, and the skin's skeleton is joint 1, which changes nothing."""
    g = Gltf()
    attrs = {"POSITION": g.positions(SKIN_COLUMN),
             "NORMAL": g.data(FLOAT, "VEC3", [[1, 0, 0]] * 6)}
    attrs.update(weight_attributes(g))
    g.mesh([{"attributes": attrs, "indices": g.indices(UNSIGNED_SHORT, SKIN_COLUMN_INDICES)}],
           "column")
    g.node(name="joint0", children=[1])
    joint1 = {"translation": [0, 1, 0], "rotation": quat([0, 0, 1], 90)}
    if joint1_scale:
        joint1 = {"scale": joint1_scale}
    g.node(name="joint1", **joint1)
    g.node(name="column", mesh=0, skin=0, translation=[100, 0, 0])
    skin = {"joints": [0, 1], "skeleton": 1}
    if inverse_bind:
        skin["inverseBindMatrices"] = mat4_accessor(
            g, [translation_matrix(0, 0, 0), translation_matrix(0, -1, 0)])
    g.doc["skins"] = [skin]
    g.scene([0, 2])
    return g


def weights_rows(middle):
    """WEIGHTS_0 rows of the column: 1 on joint 0, `middle` on the middle row, 1 on joint 1."""
    return [[1, 0, 0, 0]] * 2 + [middle] * 2 + [[0, 1, 0, 0]] * 2


def skins():
    one_set = lambda ctype: lambda g: {
        "JOINTS_0": g.data(ctype, "VEC4", [[0, 1, 0, 0]] * 6),
        "WEIGHTS_0": g.data(FLOAT, "VEC4", weights_rows([0.5, 0.5, 0, 0]))}
    skinned_document(one_set(UNSIGNED_BYTE)).write_datauri("skin_float_weights.gltf")
    skinned_document(one_set(UNSIGNED_SHORT)).write_datauri("skin_u16_joints.gltf")
    # Normalized bytes: 51/255 = 0.2 on joint 0 and 204/255 = 0.8 on joint 1 in the middle row.
    skinned_document(lambda g: {
        "JOINTS_0": g.data(UNSIGNED_BYTE, "VEC4", [[0, 1, 0, 0]] * 6),
        "WEIGHTS_0": g.data(UNSIGNED_BYTE, "VEC4",
                            [[255 * c for c in r] for r in weights_rows([0.2, 0.8, 0, 0])][:2] +
                            [[51, 204, 0, 0]] * 2 + [[0, 255, 0, 0]] * 2, normalized=True)}
    ).write_datauri("skin_u8_weights.gltf")
    # Two sets: joint 0 in WEIGHTS_0 and joint 1 in WEIGHTS_1 (same pose as the float one).
    skinned_document(lambda g: {
        "JOINTS_0": g.data(UNSIGNED_BYTE, "VEC4", [[0, 0, 0, 0]] * 6),
        "WEIGHTS_0": g.data(FLOAT, "VEC4", [[1, 0, 0, 0]] * 2 + [[0.5, 0, 0, 0]] * 2 +
                            [[0, 0, 0, 0]] * 2),
        "JOINTS_1": g.data(UNSIGNED_BYTE, "VEC4", [[1, 0, 0, 0]] * 6),
        "WEIGHTS_1": g.data(FLOAT, "VEC4", [[0, 0, 0, 0]] * 2 + [[0.5, 0, 0, 0]] * 2 +
                            [[1, 0, 0, 0]] * 2)}).write_datauri("skin_two_sets.gltf")
    # The joints are not in the scene, which holds only the mesh node: they still bend it.
    g = skinned_document(one_set(UNSIGNED_BYTE))
    g.scene([2])
    g.write_datauri("skin_joints_outside_scene.gltf")
    # Weights summing to 0.5 in the middle row: normalized, with a warning.
    skinned_document(lambda g: {
        "JOINTS_0": g.data(UNSIGNED_BYTE, "VEC4", [[0, 1, 0, 0]] * 6),
        "WEIGHTS_0": g.data(FLOAT, "VEC4", weights_rows([0.25, 0.25, 0, 0]))}
    ).write_datauri("skin_unnormalized.gltf")
    # Joint 1 mirrors x (scale -1,1,1) and holds every vertex; no inverseBindMatrices (identity).
    skinned_document(lambda g: {
        "JOINTS_0": g.data(UNSIGNED_BYTE, "VEC4", [[1, 0, 0, 0]] * 6),
        "WEIGHTS_0": g.data(FLOAT, "VEC4", [[1, 0, 0, 0]] * 6)},
        inverse_bind=False, joint1_scale=[-1, 1, 1]).write_datauri("skin_mirrored.gltf")


def morphs():
    # The unit triangle with two targets: 0 lifts every vertex by (0,0,1); 1 (sparse) moves
    # vertex 2 by (0,2,0) and tilts every normal by (1,0,0). The mesh's weights are (0.5, 0.25);
    # node "own_weights" overrides them with (1, 0) and moves by (10,0,0).
    g = Gltf()
    lift = g.data(FLOAT, "VEC3", [[0, 0, 1]] * 3)
    stretch = g.accessor(None, FLOAT, 3, "VEC3", bounds=[[0, 0, 0], [0, 2, 0]])
    g.doc["accessors"][stretch]["sparse"] = {
        "count": 1,
        "indices": {"bufferView": g.view(pack(UNSIGNED_BYTE, [2])),
                    "componentType": UNSIGNED_BYTE},
        "values": {"bufferView": g.view(pack(FLOAT, [0, 2, 0]))}}
    tilt = g.data(FLOAT, "VEC3", [[1, 0, 0]] * 3)
    prim = unit_triangle(g)
    prim["targets"] = [{"POSITION": lift}, {"POSITION": stretch, "NORMAL": tilt}]
    m = g.mesh([prim], "morphing")
    g.doc["meshes"][m]["weights"] = [0.5, 0.25]
    g.node(name="mesh_weights", mesh=0)
    g.node(name="own_weights", mesh=0, weights=[1, 0], translation=[10, 0, 0])
    g.scene([0, 1])
    g.write_datauri("morph_weights.gltf")

    # Morph, then skin: target 0 moves every vertex by (1,0,0) at weight 1, and the one joint
    # turns 90 degrees about Z. Morphing first puts vertex 0 at (0,1,0); skinning first, at (1,0,0).
    g = Gltf()
    prim = unit_triangle(g)
    prim["attributes"]["JOINTS_0"] = g.data(UNSIGNED_BYTE, "VEC4", [[0, 0, 0, 0]] * 3)
    prim["attributes"]["WEIGHTS_0"] = g.data(FLOAT, "VEC4", [[1, 0, 0, 0]] * 3)
    prim["targets"] = [{"POSITION": g.data(FLOAT, "VEC3", [[1, 0, 0]] * 3)}]
    m = g.mesh([prim], "morph_then_skin")
    g.doc["meshes"][m]["weights"] = [1]
    g.node(name="joint", rotation=quat([0, 0, 1], 90))
    g.node(name="skinned", mesh=0, skin=0)
    g.doc["skins"] = [{"joints": [0]}]
    g.scene([0, 1])
    g.write_datauri("morph_then_skin.gltf")


def bad_poses():
    def one_set(joints, weights):
        return lambda g: {"JOINTS_0": g.data(UNSIGNED_BYTE, "VEC4", joints),
                          "WEIGHTS_0": g.data(FLOAT, "VEC4", weights)}

    # Joint index 2 (with weight 1) into a skin of two joints.
    skinned_document(one_set([[0, 1, 0, 0]] * 5 + [[0, 2, 0, 0]], weights_rows([0.5, 0.5, 0, 0]))
                     ).write_datauri(bad("skin_joint_past_list.gltf"))
    # One inverse bind matrix for two joints.
    g = skinned_document(one_set([[0, 1, 0, 0]] * 6, weights_rows([0.5, 0.5, 0, 0])))
    g.doc["skins"][0]["inverseBindMatrices"] = mat4_accessor(g, [translation_matrix(0, 0, 0)])
    g.write_datauri(bad("skin_inverse_bind_count.gltf"))
    # A joint that is node 7, in a file of three nodes.
    g = skinned_document(one_set([[0, 1, 0, 0]] * 6, weights_rows([0.5, 0.5, 0, 0])))
    g.doc["skins"][0]["joints"] = [0, 7]
    g.write_datauri(bad("skin_joint_not_node.gltf"))
    # A NaN weight, and a float JOINTS_0 (which glTF does not allow) holding 1.5.
    skinned_document(one_set([[0, 1, 0, 0]] * 6, weights_rows([float("nan"), 0.5, 0, 0]))
                     ).write_datauri(bad("skin_weight_nan.gltf"))
    skinned_document(lambda g: {
        "JOINTS_0": g.data(FLOAT, "VEC4", [[0, 1, 0, 0]] * 3 + [[0, 1.5, 0, 0]] * 3),
        "WEIGHTS_0": g.data(FLOAT, "VEC4", weights_rows([0.5, 0.5, 0, 0]))}
    ).write_datauri(bad("skin_joint_not_integer.gltf"))
    # WEIGHTS_0 with 5 values for 6 vertices.
    skinned_document(one_set([[0, 1, 0, 0]] * 6, weights_rows([0.5, 0.5, 0, 0])[:5])
                     ).write_datauri(bad("skin_weights_count.gltf"))

    # Two morph targets and mesh weights of one value.
    g = Gltf()
    prim = unit_triangle(g)
    prim["targets"] = [{"POSITION": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 3)},
                       {"POSITION": g.data(FLOAT, "VEC3", [[0, 0, 2]] * 3)}]
    g.doc["meshes"] = [{"primitives": [prim], "weights": [1]}]
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("morph_weights_count.gltf"))
    # A target POSITION with 2 values for 3 vertices.
    g = Gltf()
    prim = unit_triangle(g)
    prim["targets"] = [{"POSITION": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 2)}]
    g.mesh([prim])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("morph_target_count.gltf"))


# --- Bad-input corpus (bad/): malformed files the loader must refuse or survive -----------------
# Fatal cases must throw one precise glint::Error; recoverable ones (named "warn_*") must load with
# a warning and keep the good geometry. Each is described beside its test in gltf_*_test.cpp.
# Its fuzz_* files are libFuzzer reproducers (tests/fuzz), kept as found: this does not write them.

BAD = "bad"


def bad(name):
    return os.path.join(BAD, name)


def quad_primitive(g, with_uv=False):
    """Two triangles over QUAD, facing +Z, with normals (and texture coordinates)."""
    attrs = {"POSITION": g.positions(QUAD), "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 4)}
    if with_uv:
        attrs["TEXCOORD_0"] = g.data(FLOAT, "VEC2", [[0, 1], [1, 1], [1, 0], [0, 0]])
    return {"attributes": attrs, "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])}


def quad_document(with_uv=False):
    g = Gltf()
    g.mesh([quad_primitive(g, with_uv)])
    g.scene([g.node(mesh=0)])
    return g


def bad_glb():
    js, bn = quad_document().glb_chunks()
    whole = glb(js, bn)
    write_bytes(bad("truncated.glb"), whole[:len(whole) * 2 // 3])  # The header says more.
    write_bytes(bad("bad_magic.glb"), glb(js, bn, magic=b"glTX"))
    # The BIN chunk claims 8 bytes more than the file holds: exactly its own header's size, which
    # tinygltf 2.8's bound (chunk length + JSON end <= total) forgets, so it would read past the
    # end of the file.
    write_bytes(bad("chunk_past_end.glb"), glb(js, bn, bin_length=len(bn) + 8))
    # The JSON chunk claims 8 bytes more than its text: it swallows the BIN chunk's header, and
    # what follows is read as a chunk header made of vertex data.
    write_bytes(bad("json_chunk_length.glb"), glb(js, bn, json_length=len(js) + 8))
    # Valid container, invalid JSON inside.
    write_bytes(bad("invalid_json.glb"), glb(pad4(b'{"asset": {"version": "2.0"},', b" "), bn))
    # GLB version 1 (KHR_binary_glTF, glTF 1.0).
    write_bytes(bad("version_1.glb"), whole[:4] + struct.pack("<I", 1) + whole[8:])
    # Eight bytes after the length the header gives: ignored, with a warning.
    write_bytes(bad("warn_trailing_bytes.glb"), whole + b"\0" * 8)


def bad_accessors():
    # bufferView 0 (the quad's 48 bytes of positions) moved to byte 64 of the 108-byte buffer.
    g = quad_document()
    g.doc["bufferViews"][0]["byteOffset"] = 64
    g.write_datauri(bad("view_past_buffer.gltf"))

    # The accessor starts 2^40 bytes into its 48-byte bufferView.
    g = quad_document()
    g.doc["accessors"][0]["byteOffset"] = 2 ** 40
    g.write_datauri(bad("accessor_offset_past_view.gltf"))

    # A byteOffset just below 2^64: offset + size wraps around to a small number.
    g = quad_document()
    g.doc["accessors"][0]["byteOffset"] = 2 ** 64 - 16
    g.write_datauri(bad("accessor_offset_wraps.gltf"))

    g = quad_document()
    g.doc["accessors"][0]["count"] = -1
    g.write_datauri(bad("count_negative.gltf"))

    g = quad_document()
    g.doc["accessors"][0]["count"] = 2 ** 40
    g.write_datauri(bad("count_huge.gltf"))

    # 2^28 - 1 indices (just under the element limit) of 4 bytes each: 1 GiB, from a 12-byte view.
    g = quad_document()
    g.doc["accessors"][2]["count"] = 2 ** 28 - 1
    g.doc["accessors"][2]["componentType"] = UNSIGNED_INT
    g.write_datauri(bad("index_count_huge.gltf"))

    # The indices are 0, 1, 2, 0, 2, 3 but POSITION and NORMAL now have 3 vertices.
    g = quad_document()
    g.doc["accessors"][0]["count"] = 3
    g.doc["accessors"][1]["count"] = 3
    g.write_datauri(bad("index_past_vertex_count.gltf"))

    # byteStride 4 for VEC3 float normals.
    g = quad_document()
    g.doc["bufferViews"][1]["byteStride"] = 4
    g.write_datauri(bad("normal_stride_too_small.gltf"))


def bad_files():
    g = quad_document()
    g.write_external(bad("missing_bin.gltf"), write_bin=False)

    g = quad_document(with_uv=True)
    g.doc["images"] = [{"uri": "missing.png"}]
    g.doc["textures"] = [{"source": 0}]
    g.doc["materials"] = [{"name": "textured",
                           "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    g.doc["meshes"][0]["primitives"][0]["material"] = 0
    for image, case in [("missing.png", "warn_missing_image.gltf"),
                        ("garbage.png", "warn_garbage_image.gltf"),
                        ("corrupt.png", "warn_corrupt_image.gltf"),
                        ("huge.png", "warn_huge_image.gltf")]:
        g.doc["images"][0]["uri"] = image
        g.write_datauri(bad(case))
    # A texture index in a material extension far beyond the int range (1e10).
    g = quad_document(with_uv=True)
    g.doc["extensionsUsed"] = ["KHR_materials_transmission"]
    g.doc["materials"] = [{"extensions": {"KHR_materials_transmission": {
        "transmissionFactor": 1, "transmissionTexture": {"index": 1e10}}}}]
    g.doc["meshes"][0]["primitives"][0]["material"] = 0
    g.write_datauri(bad("extension_texture_index_huge.gltf"))

    # Bytes that are no image at all; a PNG whose pixel data is not zlib; a PNG that declares
    # 10^6 x 10^6 pixels (16 TB as float RGBA) in a few bytes.
    write_bytes(bad("garbage.png"), bytes((i * 37 + 11) % 256 for i in range(256)))
    write_bytes(bad("corrupt.png"), PNG_SIGNATURE + png_header(4, 4) +
                png_chunk(b"IDAT", b"not zlib data at all") + png_chunk(b"IEND", b""))
    write_bytes(bad("huge.png"), PNG_SIGNATURE + png_header(10 ** 6, 10 ** 6) +
                png_chunk(b"IDAT", zlib.compress(b"\0" * 64)) + png_chunk(b"IEND", b""))


def bad_geometry():
    # Primitive 0: a good quad. Primitive 1: six vertices, vertex 4 NaN and vertex 5 +inf;
    # of its four triangles only (0, 1, 2) is finite. JSON cannot hold NaN: no min/max here.
    g = Gltf()
    rows = [[2, 0, 0], [3, 0, 0], [3, 1, 0], [2, 1, 0], [math.nan, 0, 0], [0, math.inf, 0]]
    pos = g.accessor(g.view(pack(FLOAT, flat(rows)), target=ARRAY_BUFFER), FLOAT, 6, "VEC3")
    bad_prim = {"attributes": {"POSITION": pos, "NORMAL": g.data(FLOAT, "VEC3", [[0, 0, 1]] * 6)},
                "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 4, 1, 5, 2, 4, 5, 3])}
    g.mesh([quad_primitive(g), bad_prim])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("warn_nan_positions.gltf"))

    # A good quad, then degenerate triangles: a repeated corner, three collinear corners, all
    # three corners equal, and a needle 2^-20 high; without normals, so flat normals are computed
    # from zero-length cross products. glint keeps them (they cannot be hit, or only edge-on).
    g = Gltf()
    rows = [[0, 0, 1], [1, 0, 1], [1, 0, 1], [0, 0, 1], [0.5, 0, 1], [1, 0, 1],
            [0.5, 0.5, 1], [0.5, 0.5, 1], [0.5, 0.5, 1], [0, 1, 1], [1, 1, 1], [0.5, 1 + 2 ** -20, 1]]
    g.mesh([{"attributes": {"POSITION": g.positions(QUAD)},
             "indices": g.indices(UNSIGNED_SHORT, [0, 1, 2, 0, 2, 3])},
            {"attributes": {"POSITION": g.positions(rows)}}])
    g.scene([g.node(mesh=0)])
    g.write_datauri(bad("degenerate_triangles.gltf"))


def bad_nodes():
    # Nodes 1 and 2 both list node 3 as a child.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="root", children=[1, 2])
    g.node(name="left", children=[3])
    g.node(name="right", children=[3])
    g.node(name="shared", mesh=0)
    g.scene([0])
    g.write_datauri(bad("two_parents.gltf"))

    # Node 0 is its own child.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="loop", mesh=0, children=[0])
    g.scene([0])
    g.write_datauri(bad("self_child.gltf"))

    # Node 1 is a root of the scene and a child of node 0.
    g = Gltf()
    g.mesh([unit_triangle(g)])
    g.node(name="parent", mesh=0, children=[1])
    g.node(name="child", mesh=0)
    g.scene([0, 1])
    g.write_datauri(bad("root_is_child.gltf"))


def bad_cameras():
    cases = [("camera_yfov_negative.gltf", "perspective", {"yfov": -0.5, "znear": 0.1}),
             ("camera_aspect_negative.gltf", "perspective",
              {"yfov": 0.8, "aspectRatio": -1.5, "znear": 0.1}),
             ("camera_xmag_zero.gltf", "orthographic",
              {"xmag": 0, "ymag": 1, "znear": 0.1, "zfar": 10}),
             ("camera_ymag_zero.gltf", "orthographic",
              {"xmag": 1, "ymag": 0, "znear": 0.1, "zfar": 10}),
             # glTF: xmag and ymag SHOULD NOT be negative (valid, but mirrors the view).
             ("warn_camera_xmag_negative.gltf", "orthographic",
              {"xmag": -2, "ymag": 1, "znear": 0.1, "zfar": 10}),
             ("warn_camera_ymag_negative.gltf", "orthographic",
              {"xmag": 2, "ymag": -1, "znear": 0.1, "zfar": 10}),
             # tinygltf reads an explicit 0 as "not given": the output's ratio is used.
             ("camera_aspect_zero.gltf", "perspective",
              {"yfov": 0.8, "aspectRatio": 0, "znear": 0.1})]
    for name, kind, params in cases:
        g = quad_document()
        g.doc["cameras"] = [{"type": kind, kind: params}]
        g.doc["scenes"][0]["nodes"].append(g.node(name="cam", camera=0, translation=[0.5, 0.5, 3]))
        g.write_datauri(bad(name))


# --- Animations (animated.gltf and bad/anim_*) ---------------------------------------------------


def key_times(g, times):
    """A sampler input; min and max as glTF requires, when they are finite (JSON has no NaN)."""
    a = g.data(FLOAT, "SCALAR", times, target=None)
    if all(math.isfinite(t) for t in times):
        g.doc["accessors"][a]["min"], g.doc["accessors"][a]["max"] = [min(times)], [max(times)]
    return a


def animation(g, name, channels):
    """channels: (node, path, interpolation, times, output accessor) each, one sampler each."""
    samplers, chans = [], []
    for node, path, interp, times, output in channels:
        chans.append({"sampler": len(samplers), "target": {"node": node, "path": path}})
        samplers.append({"input": key_times(g, times), "output": output, "interpolation": interp})
    return g.add("animations", {"name": name, "channels": chans, "samplers": samplers})


def animated_document():
    """Four animations, each on its own node, whose first keys equal the nodes' own TRS:
    0 'slide' moves node 0 (LINEAR translation, non-uniform keys) and scales it (STEP);
    1 'spin' turns node 1 about +Z by 90 degrees in 1 s (LINEAR, quantized to normalized shorts);
    2 'dolly' moves the camera node 2 from z = 5 to z = 10 in 2 s (CUBICSPLINE, flat tangents);
    3 'morph' animates node 3's two morph weights (LINEAR)."""
    g = Gltf()
    g.mesh([unit_triangle(g)], "triangle")
    deltas = g.positions([[0, 0, 0.5]] * 3)
    prim = unit_triangle(g)
    prim["targets"] = [{"POSITION": deltas}, {"POSITION": deltas}]
    g.mesh([prim], "morphing")
    g.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}]
    g.node(name="mover", mesh=0, translation=[1, 2, 3])
    g.node(name="spinner", mesh=0, translation=[-2, 0, 0])
    g.node(name="cam", camera=0, translation=[0, 0, 5])
    g.node(name="morpher", mesh=1, translation=[0, -2, 0], weights=[0, 0])
    g.scene([0, 1, 2, 3])
    q90 = [round(c * 32767) for c in quat([0, 0, 1], 90)]
    animation(g, "slide", [
        (0, "translation", "LINEAR", [0, 1, 3],
         g.data(FLOAT, "VEC3", [[1, 2, 3], [3, 2, 3], [3, 6, 3]], target=None)),
        (0, "scale", "STEP", [0, 1], g.data(FLOAT, "VEC3", [[1, 1, 1], [2, 2, 2]], target=None))])
    animation(g, "spin", [
        (1, "rotation", "LINEAR", [0, 1],
         g.data(SHORT, "VEC4", [[0, 0, 0, 32767], q90], target=None, normalized=True))])
    # CUBICSPLINE: in-tangent, value, out-tangent per key.
    animation(g, "dolly", [
        (2, "translation", "CUBICSPLINE", [0, 2],
         g.data(FLOAT, "VEC3", [[0, 0, 0], [0, 0, 5], [0, 0, 0], [0, 0, 0], [0, 0, 10], [0, 0, 0]],
                target=None))])
    animation(g, "morph", [
        (3, "weights", "LINEAR", [0, 1], g.data(FLOAT, "SCALAR", [0, 0, 1, 0.5], target=None))])
    return g


def animations():
    animated_document().write_datauri("animated.gltf")
    pointer_document().write_datauri("animation_pointer.gltf")
    # The same animations with the camera node left out of the scene: a file glint frames itself.
    g = animated_document()
    g.doc["scenes"][0]["nodes"] = [0, 1, 3]
    g.write_datauri("animated_no_camera.gltf")


def pointer_document():
    """KHR_animation_pointer: one animation 'pointers', LINEAR from t = 0 to 1, whose channels
    move node 0 by (2,0,0), morph mesh 0 by weight 0 -> 1, take material 0 'glow' from white to
    (0, 0.5, 1) with emissive (0,0,0) -> (1,0.5,0) at strength 1 -> 5, slide material 1's base
    colour texture by offset (0,0) -> (0.5,0.25), widen camera 0 from yfov 0.8 to 1.2, and turn
    light 0 from 10 to 30 and from white to red. Two more channels point where glint animates
    nothing (material 0's doubleSided, a node that does not exist): one warning each."""
    g = Gltf()
    prim = unit_triangle(g)
    prim["targets"] = [{"POSITION": g.positions([[0, 0, 1]] * 3)}]
    prim["material"] = 0
    g.mesh([prim], "morphing")
    g.doc["meshes"][0]["weights"] = [0]
    textured = unit_triangle(g)
    textured["attributes"]["TEXCOORD_0"] = g.data(FLOAT, "VEC2", [[0, 0], [1, 0], [0, 1]])
    textured["material"] = 1
    g.mesh([textured], "textured")
    png = png_bytes(2, 2, [[(255, 0, 0, 255), (0, 255, 0, 255)],
                           [(0, 0, 255, 255), (255, 255, 255, 255)]])
    g.doc["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(png).decode()}]
    g.doc["textures"] = [{"source": 0}]
    transform = {"KHR_texture_transform": {"offset": [0, 0]}}
    g.doc["materials"] = [
        {"name": "glow", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]},
         "emissiveFactor": [0, 0, 0],
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 1}}},
        {"name": "textured",
         "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": transform}}}]
    g.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}]
    g.doc["extensionsUsed"] = ["KHR_animation_pointer", "KHR_lights_punctual",
                               "KHR_materials_emissive_strength", "KHR_texture_transform"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 1, 1], "intensity": 10}]}}
    g.node(name="moved", mesh=0)
    g.node(name="textured", mesh=1, translation=[0, -2, 0])
    g.node(name="cam", camera=0, translation=[0, 0, 5])
    g.node(name="lamp", translation=[0, 3, 0],
           extensions={"KHR_lights_punctual": {"light": 0}})
    g.scene([0, 1, 2, 3])
    channels = [
        ("/nodes/0/translation", "VEC3", [[0, 0, 0], [2, 0, 0]]),
        ("/meshes/0/weights", "SCALAR", [0, 1]),
        ("/materials/0/pbrMetallicRoughness/baseColorFactor", "VEC4",
         [[1, 1, 1, 1], [0, 0.5, 1, 1]]),
        ("/materials/0/emissiveFactor", "VEC3", [[0, 0, 0], [1, 0.5, 0]]),
        ("/materials/0/extensions/KHR_materials_emissive_strength/emissiveStrength", "SCALAR",
         [1, 5]),
        ("/materials/1/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/"
         "offset", "VEC2", [[0, 0], [0.5, 0.25]]),
        ("/cameras/0/perspective/yfov", "SCALAR", [0.8, 1.2]),
        ("/extensions/KHR_lights_punctual/lights/0/intensity", "SCALAR", [10, 30]),
        ("/extensions/KHR_lights_punctual/lights/0/color", "VEC3", [[1, 1, 1], [1, 0, 0]]),
        ("/materials/0/doubleSided", "SCALAR", [0, 1]),
        ("/nodes/9/translation", "VEC3", [[0, 0, 0], [1, 1, 1]]),
    ]
    times = key_times(g, [0, 1])
    samplers, chans = [], []
    for pointer, kind, values in channels:
        chans.append({"sampler": len(samplers), "target": {
            "path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": pointer}}}})
        samplers.append({"input": times, "interpolation": "LINEAR",
                         "output": g.data(FLOAT, kind, values, target=None)})
    g.add("animations", {"name": "pointers", "channels": chans, "samplers": samplers})
    return g


def bad_animations():
    """Each breaks animation 0 'slide' (channel 0: translation, sampler 0; channel 1: scale)."""
    def broken(name, edit):
        g = animated_document()
        edit(g, g.doc["animations"][0], g.doc["accessors"])
        g.write_datauri(bad(name))

    def set_times(g, anim, times):
        anim["samplers"][0]["input"] = key_times(g, times)

    broken("anim_nan_input.gltf", lambda g, a, acc: set_times(g, a, [0, math.nan, 3]))
    broken("anim_infinite_output.gltf", lambda g, a, acc: a["samplers"][0].update(
        output=g.accessor(g.view(pack(FLOAT, [1, 2, 3, math.inf, 2, 3, 3, 6, 3])), FLOAT, 3,
                          "VEC3")))  # No min/max: JSON has no infinity.
    broken("anim_input_not_increasing.gltf", lambda g, a, acc: set_times(g, a, [0, 1, 1]))
    broken("anim_cubic_count.gltf",
           lambda g, a, acc: a["samplers"][0].update(interpolation="CUBICSPLINE"))
    broken("anim_linear_count.gltf", lambda g, a, acc: set_times(g, a, [0, 1]))
    broken("anim_target_node_missing.gltf",
           lambda g, a, acc: a["channels"][0]["target"].update(node=99))
    broken("anim_sampler_missing.gltf", lambda g, a, acc: a["channels"][0].update(sampler=7))
    broken("anim_matrix_node.gltf", lambda g, a, acc: (
        g.doc["nodes"][0].pop("translation"),
        g.doc["nodes"][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1])))
    broken("warn_anim_unknown_path.gltf",
           lambda g, a, acc: a["channels"][1]["target"].update(path="colour"))

    # Animation 3 'morph': three weights for a mesh of two morph targets.
    g = animated_document()
    g.doc["animations"][3]["samplers"][0]["output"] = g.data(FLOAT, "SCALAR", [0, 0, 1],
                                                             target=None)
    g.write_datauri(bad("anim_weights_count.gltf"))

    # KHR_animation_pointer channels (one on a node, one without): ignored, one warning.
    g = animated_document()
    g.doc["extensionsUsed"] = ["KHR_animation_pointer"]
    ptr = {"KHR_animation_pointer": {"pointer": "/materials/0/emissiveFactor"}}
    g.doc["animations"][0]["channels"].append(
        {"sampler": 1, "target": {"node": 0, "path": "pointer", "extensions": ptr}})
    g.doc["animations"][1]["channels"].append(
        {"sampler": 0, "target": {"node": 1, "path": "pointer", "extensions": ptr}})
    g.write_datauri(bad("warn_anim_pointer.gltf"))


def bad_inputs():
    bad_glb()
    bad_accessors()
    bad_files()
    bad_geometry()
    bad_nodes()
    bad_cameras()
    bad_poses()
    bad_animations()


def orchard_nodes():
    """scenes/orchard.gltf with each EXT_mesh_gpu_instancing node's copies written out as child
    nodes of it (glint flattens those): the golden test `orchard_nodes` renders it against
    orchard.png, so that the instanced render must be the flattened one's."""
    with open(os.path.join(os.path.dirname(OUT), "..", "..", "scenes", "orchard.gltf")) as f:
        doc = json.load(f)
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])

    def floats(accessor, width):
        a = doc["accessors"][accessor]
        view = doc["bufferViews"][a["bufferView"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        values = struct.unpack_from(f"<{a['count'] * width}f", blob, start)
        return [list(values[k * width:(k + 1) * width]) for k in range(a["count"])]

    for node in list(doc["nodes"]):
        ext = node.get("extensions", {}).pop("EXT_mesh_gpu_instancing", None)
        if ext is None:
            continue
        if not node["extensions"]:
            del node["extensions"]
        attrs = ext["attributes"]
        t, r, sc = floats(attrs["TRANSLATION"], 3), floats(attrs["ROTATION"], 4), \
            floats(attrs["SCALE"], 3)
        mesh = node.pop("mesh")
        node["children"] = []
        for k in range(len(t)):
            node["children"].append(len(doc["nodes"]))
            doc["nodes"].append({"name": f"{node['name']}-{k}", "translation": t[k],
                                 "rotation": r[k], "scale": sc[k], "mesh": mesh})
    doc["extensionsUsed"].remove("EXT_mesh_gpu_instancing")
    for image in doc.get("images", []):  # The scene's own textures, from here.
        image["uri"] = "../../../scenes/" + image["uri"]
    doc["asset"]["extras"] = {"description": "scenes/orchard.gltf, its instances as nodes"}
    with open(os.path.join(OUT, "orchard_nodes.gltf"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def main():
    os.makedirs(os.path.join(OUT, BAD), exist_ok=True)
    triangle_datauri()
    external_buffer()
    no_indices()
    indexed_quad("u8_indices.gltf", UNSIGNED_BYTE)
    indexed_quad("u32_indices.gltf", UNSIGNED_INT)
    strip()
    fan()
    interleaved_stride()
    normalized_attrs()
    sparse()
    matrix_vs_trs()
    gpu_instancing()
    mirrored()
    no_normals()
    points_lines()
    cameras()
    lights()
    materials()
    material_extensions()
    texture_order()
    layered_materials()
    diffuse_transmission_dispersion()
    specular_glossiness()
    excluded_extensions()
    bad_volumes()
    variants()
    normal_map()
    checker()
    scene_select()
    mesh_glb()
    skins()
    morphs()
    animations()
    errors()
    bad_inputs()
    orchard_nodes()


if __name__ == "__main__":
    main()
