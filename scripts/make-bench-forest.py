#!/usr/bin/env python3
"""Writes a forest: one mesh (a bumpy sphere of about TRIANGLES triangles) on a grid of COPIES
places, each turned, scaled and some mirrored, over a ground quad, as two glTF files of the same
scene: OUT_instanced.gltf draws the copies through EXT_mesh_gpu_instancing (glint stores the mesh
once, under a tree of instances), OUT_nodes.gltf through one node per copy (glint writes every
copy out as triangles of its own). For comparing the two's memory, build time and speed
(`glint render ... --timings`); a benchmark, never run in CI.

usage: make-bench-forest.py TRIANGLES COPIES OUT
"""

import array
import json
import math
import os
import random
import sys


def sphere(triangles):
    """A unit sphere with a bumpy radius, about `triangles` triangles, indexed."""
    rings = max(4, int(math.sqrt(triangles / 4)))
    segments = 2 * rings
    positions, normals, indices = [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            d = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            radius = 1 + 0.08 * math.sin(7 * theta) * math.cos(5 * phi)
            positions.append([radius * c for c in d])
            normals.append(list(d))
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            indices += [a, a + 1, b, a + 1, b + 1, b]
    return positions, normals, indices


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: make-bench-forest.py TRIANGLES COPIES OUT")
    triangles, copies, out = int(float(sys.argv[1])), int(float(sys.argv[2])), sys.argv[3]
    if not (100 <= triangles <= 10_000_000 and 1 <= copies <= 10_000_000):
        sys.exit("make-bench-forest.py: TRIANGLES in [1e2, 1e7] and COPIES in [1, 1e7]")
    positions, normals, indices = sphere(triangles)
    side = math.ceil(math.sqrt(copies))
    rng = random.Random(1)
    places = []
    for k in range(copies):
        x, z = (k % side - side / 2) * 3.0, (k // side - side / 2) * 3.0
        s = 0.6 + 0.6 * rng.random()
        angle = 2 * math.pi * rng.random()
        places.append(([x, s, z], [0, math.sin(angle / 2), 0, math.cos(angle / 2)],
                       [-s if k % 5 == 0 else s, s * (0.8 + 0.4 * rng.random()), s]))
    extent = side * 1.5 + 3
    ground = [[-extent, 0, -extent], [extent, 0, -extent], [extent, 0, extent], [-extent, 0, extent]]

    blob = bytearray()

    def add(values, code):
        while len(blob) % 4:
            blob.append(0)
        start = len(blob)
        blob.extend(array.array(code, values).tobytes())
        return start, len(blob) - start

    views, accessors = [], []

    def accessor(values, code, component, kind, count, bounds=None, target=None):
        offset, length = add(values, code)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": length}
        if target:
            view["target"] = target
        views.append(view)
        a = {"bufferView": len(views) - 1, "componentType": component, "count": count,
             "type": kind}
        if bounds:
            a["min"], a["max"] = bounds
        accessors.append(a)
        return len(accessors) - 1

    flat = lambda rows: [c for row in rows for c in row]
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    pos = accessor(flat(positions), "f", 5126, "VEC3", len(positions), (lo, hi), 34962)
    nrm = accessor(flat(normals), "f", 5126, "VEC3", len(normals), None, 34962)
    idx = accessor(indices, "I", 5125, "SCALAR", len(indices), None, 34963)
    gpos = accessor(flat(ground), "f", 5126, "VEC3", 4,
                    ([-extent, 0, -extent], [extent, 0, extent]), 34962)
    gidx = accessor([0, 2, 1, 0, 3, 2], "I", 5125, "SCALAR", 6, None, 34963)
    translations = accessor(flat(p[0] for p in places), "f", 5126, "VEC3", copies)
    rotations = accessor(flat(p[1] for p in places), "f", 5126, "VEC4", copies)
    scales = accessor(flat(p[2] for p in places), "f", 5126, "VEC3", copies)
    base = os.path.basename(out)
    materials = [{"pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.6, 0.25, 1],
                                           "metallicFactor": 0, "roughnessFactor": 0.7}},
                 {"pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.55, 0.5, 1],
                                           "metallicFactor": 0, "roughnessFactor": 0.9}}]
    meshes = [{"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx,
                               "material": 0}]},
              {"primitives": [{"attributes": {"POSITION": gpos}, "indices": gidx, "material": 1}]}]
    camera = {"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}
    eye = [extent * 0.9, extent * 0.5, extent * 0.9]
    look = [-e for e in eye]
    n = math.sqrt(sum(c * c for c in look))
    # A camera looking at the middle: yaw about Y, then pitch down.
    yaw = math.atan2(-look[0], -look[2])
    pitch = math.asin(look[1] / n)
    qy = [0, math.sin(yaw / 2), 0, math.cos(yaw / 2)]
    qx = [math.sin(pitch / 2), 0, 0, math.cos(pitch / 2)]
    rot = [qy[3] * qx[0], qy[1] * qx[3], -qy[1] * qx[0], qy[3] * qx[3]]
    for name, instanced in (("instanced", True), ("nodes", False)):
        nodes = [{"mesh": 1}, {"camera": 0, "translation": eye, "rotation": rot}]
        if instanced:
            nodes.append({"mesh": 0, "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {
                "TRANSLATION": translations, "ROTATION": rotations, "SCALE": scales}}}})
        else:
            nodes += [{"mesh": 0, "translation": t, "rotation": r, "scale": s}
                      for t, r, s in places]
        doc = {"asset": {"version": "2.0", "generator": "glint make-bench-forest.py"},
               "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes,
               "meshes": meshes, "materials": materials, "cameras": [camera],
               "accessors": accessors, "bufferViews": views,
               "buffers": [{"byteLength": len(blob), "uri": base + ".bin"}]}
        if instanced:
            doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
        with open(f"{out}_{name}.gltf", "w") as f:
            json.dump(doc, f)
    with open(out + ".bin", "wb") as f:
        f.write(blob)
    print(f"{out}_instanced.gltf, {out}_nodes.gltf: {copies} copies of {len(indices) // 3} "
          f"triangles ({copies * len(indices) // 3} in all)")


if __name__ == "__main__":
    main()
