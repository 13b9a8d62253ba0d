#!/usr/bin/env python3
"""Writes N long thin triangles at random angles, over a floor, as glTF (.gltf + .bin).

Each sliver is 0.8 long and 0.004 wide, placed and turned at random (a fixed seed) in the cube
[-1, 1]^3: a scene like grass, hair or a wireframe, whose triangles' boxes are almost all empty
space. It is the case `glint bench --split-budget` is for.

usage: make-bench-slivers.py TRIANGLES OUT.gltf
"""

import array
import json
import math
import os
import random
import sys


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make-bench-slivers.py TRIANGLES OUT.gltf")
    try:
        wanted = int(float(sys.argv[1]))
    except ValueError:
        sys.exit(f"make-bench-slivers.py: TRIANGLES must be a number, not '{sys.argv[1]}'")
    if not 1 <= wanted <= 50_000_000:
        sys.exit(f"make-bench-slivers.py: TRIANGLES must be in [1, 5e7], not {wanted}")
    out = sys.argv[2]
    rng = random.Random(1)
    positions = array.array("f")
    for _ in range(wanted):
        base = [rng.uniform(-1.0, 1.0) for _ in range(3)]
        along = unit([rng.gauss(0.0, 1.0) for _ in range(3)])
        across = [rng.gauss(0.0, 1.0) for _ in range(3)]
        dot = sum(a * b for a, b in zip(across, along))
        across = unit([a - dot * b for a, b in zip(across, along)])
        positions.extend(base)
        positions.extend(b + 0.004 * a for b, a in zip(base, across))
        positions.extend(b + 0.8 * a for b, a in zip(base, along))
    floor = [(-3, -1.2, -3), (3, -1.2, 3), (3, -1.2, -3), (-3, -1.2, -3), (-3, -1.2, 3), (3, -1.2, 3)]
    for p in floor:
        positions.extend(p)
    lo = [min(positions[a::3]) for a in range(3)]
    hi = [max(positions[a::3]) for a in range(3)]
    bin_path = os.path.splitext(out)[0] + ".bin"
    with open(bin_path, "wb") as f:
        positions.tofile(f)
    gltf = {
        "asset": {"version": "2.0", "generator": "glint scripts/make-bench-slivers.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.0, 0.5, 4.5]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.01}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
        "materials": [{"doubleSided": True,
                       "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0]}}],
        "buffers": [{"uri": os.path.basename(bin_path), "byteLength": len(positions) * 4}],
        "bufferViews": [{"buffer": 0, "byteLength": len(positions) * 4, "target": 34962}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions) // 3,
                       "type": "VEC3", "min": lo, "max": hi}],
    }
    with open(out, "w") as f:
        json.dump(gltf, f)
    print(f"{out}: {len(positions) // 9} triangles")


if __name__ == "__main__":
    main()
