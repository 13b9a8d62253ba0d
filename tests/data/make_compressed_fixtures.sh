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
