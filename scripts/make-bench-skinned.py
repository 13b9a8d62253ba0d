#!/usr/bin/env python3
"""Writes a field of skinned, animated columns of about N triangles in all as glTF (.gltf + .bin),
for timing animation sequences (scripts/bench-sequence.py).

Each column is a tube of quads up a chain of four joints; one animation, 'sway', bends every
chain back and forth over 2 s, each column in its own phase and plane, so that a pose moves
every vertex and neighbouring columns move apart and together (what a refit has to follow).

usage: make-bench-skinned.py TRIANGLES OUT.gltf
"""

import array
import json
import math
import os
import sys

JOINTS = 4  # Per column: a chain from the base up.
HEIGHT = 2.0  # Of a column; joint k sits at k * HEIGHT / JOINTS.
KEYS = 9  # Animation keys, 0.25 s apart.


def quat(axis, degrees):
    half = math.radians(degrees) / 2
    return [axis[0] * math.sin(half), axis[1] * math.sin(half), axis[2] * math.sin(half),
            math.cos(half)]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make-bench-skinned.py TRIANGLES OUT.gltf")
    try:
        wanted = int(float(sys.argv[1]))
    except ValueError:
        sys.exit(f"make-bench-skinned.py: TRIANGLES must be a number, not '{sys.argv[1]}'")
    if not 1000 <= wanted <= 20_000_000:
        sys.exit(f"make-bench-skinned.py: TRIANGLES must be in [1e3, 2e7], not {wanted}")
    out = sys.argv[2]
    columns_per_side = 8
    columns = columns_per_side ** 2
    # rings x segments quads per column, segments = rings / 2.
    rings = max(4, round(math.sqrt(wanted / columns)))
    segments = max(3, rings // 2)
    radius, spacing = 0.12, 0.5

    # One column mesh shared by every column's skin: positions about its own axis.
    positions, normals = array.array("f"), array.array("f")
    joints, weights = array.array("B"), array.array("f")
    for i in range(rings + 1):
        y = HEIGHT * i / rings
        s = min(y / (HEIGHT / JOINTS), JOINTS - 1.0)
        k = min(int(s), JOINTS - 2)
        f = s - k
        for j in range(segments + 1):
            a = 2 * math.pi * j / segments
            c, d = math.cos(a), -math.sin(a)
            positions.extend([radius * c, y, radius * d])
            normals.extend([c, 0.0, d])
            joints.extend([k, k + 1, 0, 0])
            weights.extend([1.0 - f, f, 0.0, 0.0])
    indices = array.array("I")
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            b, c, d = a + segments + 1, a + segments + 2, a + 1
            indices.extend([a, d, c, a, c, b])

    inverse_binds = array.array("f")
    for k in range(JOINTS):
        inverse_binds.extend([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -k * HEIGHT / JOINTS, 0, 1])
    times = array.array("f", [0.25 * k for k in range(KEYS)])

    blob = bytearray()
    views, accessors = [], []

    def add(data, count, kind, component, target=None, bounds=None):
        blob.extend(bytes(-len(blob) % 4))
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
        if target:
            view["target"] = target
        blob.extend(data)
        views.append(view)
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count,
                    "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    vertices = len(positions) // 3
    mesh = {"name": "column", "primitives": [{
        "attributes": {
            "POSITION": add(positions.tobytes(), vertices, "VEC3", 5126, 34962,
                            ([-radius, 0, -radius], [radius, HEIGHT, radius])),
            "NORMAL": add(normals.tobytes(), vertices, "VEC3", 5126, 34962),
            "JOINTS_0": add(joints.tobytes(), vertices, "VEC4", 5121, 34962),
            "WEIGHTS_0": add(weights.tobytes(), vertices, "VEC4", 5126, 34962)},
        "indices": add(indices.tobytes(), len(indices), "SCALAR", 5125, 34963),
        "material": 0}]}
    binds = add(inverse_binds.tobytes(), JOINTS, "MAT4", 5126)
    key_times = add(times.tobytes(), KEYS, "SCALAR", 5126, bounds=([0.0], [times[-1]]))

    nodes, skins, channels, samplers, roots = [], [], [], [], []
    for n in range(columns):
        x = (n % columns_per_side - (columns_per_side - 1) / 2) * spacing
        z = (n // columns_per_side - (columns_per_side - 1) / 2) * spacing
        phase = 2 * math.pi * n / columns
        axis = [math.cos(phase), 0.0, math.sin(phase)]
        chain = []
        for k in range(JOINTS):
            node = {"name": f"column{n}-joint{k}",
                    "translation": [x, 0.0, z] if k == 0 else [0.0, HEIGHT / JOINTS, 0.0]}
            nodes.append(node)
            if chain:
                nodes[chain[-1]]["children"] = [len(nodes) - 1]
            chain.append(len(nodes) - 1)
            if k == 0:
                continue
            turn = array.array("f")
            for t in times:
                turn.extend(quat(axis, 25 * math.sin(math.pi * t + phase)))
            samplers.append({"input": key_times, "interpolation": "LINEAR",
                             "output": add(turn.tobytes(), KEYS, "VEC4", 5126)})
            channels.append({"sampler": len(samplers) - 1,
                             "target": {"node": chain[-1], "path": "rotation"}})
        skins.append({"joints": chain, "inverseBindMatrices": binds})
        nodes.append({"name": f"column{n}", "mesh": 0, "skin": n})
        roots += [chain[0], len(nodes) - 1]

    doc = {
        "asset": {"version": "2.0", "generator": "glint scripts/make-bench-skinned.py"},
        "scene": 0, "scenes": [{"nodes": roots}], "nodes": nodes, "meshes": [mesh],
        "skins": skins, "animations": [{"name": "sway", "channels": channels,
                                        "samplers": samplers}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.5, 0.8, 1],
                                                "metallicFactor": 0, "roughnessFactor": 0.6}}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": len(blob), "uri": os.path.basename(out)[:-5] + ".bin"}]}
    with open(out[:-5] + ".bin", "wb") as f:
        f.write(blob)
    with open(out, "w") as f:
        json.dump(doc, f)
    print(f"{out}: {columns} columns of {2 * rings * segments} triangles, "
          f"{columns * 2 * rings * segments} in all")


if __name__ == "__main__":
    main()
