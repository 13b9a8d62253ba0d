#!/usr/bin/env python3
"""Writes a noisy terrain of about N triangles as glTF (.gltf + .bin), for `glint bench` scaling.

The terrain always covers the same 2 x 2 square with the same hills (a sum of sine octaves), only
finer, so that ray cost can be compared across triangle counts: k x k quads, 2 k^2 triangles.

usage: make-bench-terrain.py TRIANGLES OUT.gltf
"""

import array
import json
import math
import os
import sys


def height(x, z):
    h = 0.0
    amplitude, frequency = 0.25, 1.7
    for octave in range(5):
        h += amplitude * math.sin(frequency * x + 1.3 * octave) * math.cos(frequency * z - 0.7 * octave)
        amplitude *= 0.5
        frequency *= 2.1
    return h


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make-bench-terrain.py TRIANGLES OUT.gltf")
    try:
        wanted = int(float(sys.argv[1]))
    except ValueError:
        sys.exit(f"make-bench-terrain.py: TRIANGLES must be a number, not '{sys.argv[1]}'")
    if not 2 <= wanted <= 50_000_000:
        sys.exit(f"make-bench-terrain.py: TRIANGLES must be in [2, 5e7], not {wanted}")
    out = sys.argv[2]
    k = max(1, round(math.sqrt(wanted / 2)))
    positions = array.array("f")
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for j in range(k + 1):
        for i in range(k + 1):
            x, z = -1.0 + 2.0 * i / k, -1.0 + 2.0 * j / k
            p = (x, height(x, z), z)
            positions.extend(p)
            for a in range(3):
                lo[a] = min(lo[a], p[a])
                hi[a] = max(hi[a], p[a])
    indices = array.array("I")
    for j in range(k):
        for i in range(k):
            v = j * (k + 1) + i
            indices.extend((v, v + k + 1, v + 1, v + 1, v + k + 1, v + k + 2))
    bin_path = os.path.splitext(out)[0] + ".bin"
    with open(bin_path, "wb") as f:
        positions.tofile(f)
        indices.tofile(f)
    pos_bytes, idx_bytes = len(positions) * 4, len(indices) * 4
    gltf = {
        "asset": {"version": "2.0", "generator": "glint scripts/make-bench-terrain.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        # The camera looks down on the terrain at 40 degrees from above its near edge.
        "nodes": [{"mesh": 0},
                  {"camera": 0, "translation": [0.0, 1.6, 2.1],
                   "rotation": [math.sin(math.radians(-20)), 0.0, 0.0, math.cos(math.radians(-20))]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.01}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"uri": os.path.basename(bin_path), "byteLength": pos_bytes + idx_bytes}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": pos_bytes, "target": 34962},
            {"buffer": 0, "byteOffset": pos_bytes, "byteLength": idx_bytes, "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions) // 3,
             "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
    }
    with open(out, "w") as f:
        json.dump(gltf, f)
    print(f"{out}: {len(indices) // 3} triangles")


if __name__ == "__main__":
    main()
