#!/usr/bin/env bash
# Rewrites the compressed-glTF fixtures from the project's own scenes/multi_camera.gltf. Needs
# gltf-transform (npm install -g @gltf-transform/cli; 4.5.1 made the committed files) and
# python3. Not run by the tests, which read the committed files.
set -euo pipefail
cd "$(dirname "$0")/gltf"
src=../../../scenes/multi_camera.gltf
gltf-transform draco "$src" draco_scene.gltf   # Leaves the strip and fan uncompressed.
gltf-transform draco "$src" draco_scene.glb
gltf-transform meshopt "$src" meshopt_scene.glb  # Quantized too, with octahedral normals.
gltf-transform meshopt "$src" meshopt_scene.gltf
# The same file with its fallback buffer's byteLength cut to the BIN chunk's size: the views
# then run past the end of the buffer they decode into.
python3 - <<'PY'
import json, struct
b = open('meshopt_scene.glb', 'rb').read()
n = struct.unpack_from('<I', b, 12)[0]
j, rest = json.loads(b[20:20 + n]), b[20 + n:]
size = struct.unpack_from('<I', rest, 0)[0]
for buf in j['buffers']:
    if buf.get('extensions', {}).get('EXT_meshopt_compression', {}).get('fallback'):
        buf['byteLength'] = min(buf['byteLength'], size)
t = json.dumps(j, separators=(',', ':')).encode()
t += b' ' * (-len(t) % 4)
out = b'glTF' + struct.pack('<II', 2, 20 + len(t) + len(rest)) + struct.pack('<I', len(t)) + b'JSON' + t + rest
open('bad/meshopt_short_fallback.glb', 'wb').write(out)
PY
# A Draco point cloud (a POINTS primitive; gltf-transform compresses triangles only) next to an
# uncompressed triangle, from draco_encoder (Debian's draco-tools), positions unquantized.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
python3 - "$scratch" <<'PY'
import sys
pts = [(x, y, z) for x in (0, 1) for y in (0, 2) for z in (0, 3)]
with open(sys.argv[1] + '/points.ply', 'w') as f:
    f.write('ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n'
            'property float z\nend_header\n')
    f.writelines('%g %g %g\n' % p for p in pts)
PY
draco_encoder -point_cloud -i "$scratch/points.ply" -o "$scratch/points.drc" -qp 0 >/dev/null
python3 - "$scratch/points.drc" <<'PY'
import base64, json, struct, sys
drc = open(sys.argv[1], 'rb').read()
tri = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)
pad = b'\0' * (-len(drc) % 4)
data = tri + drc + pad
doc = {
    "asset": {"version": "2.0", "generator": "glint make_compressed_fixtures.sh"},
    "extensionsUsed": ["KHR_draco_mesh_compression"],
    "extensionsRequired": ["KHR_draco_mesh_compression"],
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": len(drc)}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0]},
        {"componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 2, 3]}],
    "meshes": [{"primitives": [
        {"attributes": {"POSITION": 0}},
        {"attributes": {"POSITION": 1}, "mode": 0, "extensions": {
            "KHR_draco_mesh_compression": {"bufferView": 1, "attributes": {"POSITION": 0}}}}]}],
    "nodes": [{"mesh": 0}],
    "scenes": [{"nodes": [0]}],
}
open('draco_points.gltf', 'w').write(json.dumps(doc, indent=1) + '\n')
PY
