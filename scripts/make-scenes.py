#!/usr/bin/env python3
"""Writes glint's own glTF 2.0 scenes into scenes/.

    scripts/make-scenes.py [OUTPUT_FOLDER]     (default: the repository's scenes/)

Each scene is one .gltf file whose buffer is embedded as a base64 data URI. Texture images are
PNG files in textures/ beside the scenes, drawn with OpenImageIO's oiiotool. Running the script
again rewrites the same bytes, so the generated files are committed and any change shows up in
review as a diff.

The script uses only the Python standard library. It is laid out bottom-up: vector maths,
geometry (each primitive a `Mesh`), a small glTF writer (`Gltf`), the textures, and then one
function per scene.
"""

import base64
import json
import math
import struct
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

# --- Vector maths -------------------------------------------------------------------------------
# Vectors are tuples of floats; quaternions are (x, y, z, w) as glTF stores them.


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    return scale(a, 1.0 / math.sqrt(dot(a, a)))


def axis_angle(axis, degrees):
    """The quaternion rotating by `degrees` about `axis` (counter-clockwise looking down it)."""
    half = math.radians(degrees) / 2
    return (*scale(normalize(axis), math.sin(half)), math.cos(half))


def quat_from_axes(x, y, z):
    """The quaternion of the rotation matrix with orthonormal columns x, y, z (Shepperd's method:
    divide by the largest of the four candidate diagonals, so the square root is never small)."""
    trace = x[0] + y[1] + z[2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = ((y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s, s / 4)
    elif x[0] > y[1] and x[0] > z[2]:
        s = 2 * math.sqrt(1 + x[0] - y[1] - z[2])
        q = (s / 4, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s)
    elif y[1] > z[2]:
        s = 2 * math.sqrt(1 + y[1] - x[0] - z[2])
        q = ((y[0] + x[1]) / s, s / 4, (z[1] + y[2]) / s, (z[0] - x[2]) / s)
    else:
        s = 2 * math.sqrt(1 + z[2] - x[0] - y[1])
        q = ((z[0] + x[2]) / s, (z[1] + y[2]) / s, s / 4, (x[1] - y[0]) / s)
    return q if q[3] >= 0 else scale(q, -1)


def look_at(eye, target, up=(0, 1, 0)):
    """The rotation that turns a glTF camera or light (which looks down its local -Z, +Y up) at
    `target` from `eye`."""
    back = normalize(sub(eye, target))
    right = normalize(cross(up, back))
    return quat_from_axes(right, cross(back, right), back)


def rotate(q, v):
    """v rotated by the unit quaternion q."""
    u, w = q[:3], q[3]
    t = scale(cross(u, v), 2)
    return add(add(v, scale(t, w)), cross(u, t))


def matrix(translation=(0, 0, 0), rotation=(0, 0, 0, 1), scaling=(1, 1, 1)):
    """The column-major 4x4 matrix T * R * S, as a glTF node's `matrix`."""
    columns = [scale(rotate(rotation, axis), s)
               for axis, s in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1)), scaling)]
    return [*columns[0], 0, *columns[1], 0, *columns[2], 0, *translation, 1]


def tidy(x):
    """x as the shortest decimal that still reads back as the same 32-bit float, so that the JSON
    shows 0.3 rather than 0.30000001192092896 and accessor bounds match the binary data."""
    single = struct.unpack("<f", struct.pack("<f", x))[0]
    for digits in range(1, 10):
        short = float(f"{single:.{digits}g}")
        if struct.pack("<f", short) == struct.pack("<f", single):
            return 0.0 if short == 0 else short  # No "-0.0" in the JSON.
    return single


def tidy_all(values):
    return [tidy(v) for v in values]


# --- Geometry -----------------------------------------------------------------------------------

TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 4, 5, 6


@dataclass
class Mesh:
    """The vertex arrays and indices of one glTF primitive. Front faces wind counter-clockwise
    seen from the side the normals point to (glTF 3.7.2.1)."""

    positions: list
    normals: list
    uvs: list
    indices: list
    colors: list = field(default_factory=list)
    mode: int = TRIANGLES
    tangents: list = field(default_factory=list)  # XYZW, W the bitangent's sign (glTF 3.7.2.1).


def merge(*meshes):
    """One TRIANGLES mesh holding all the given TRIANGLES meshes."""
    out = Mesh([], [], [], [])
    for m in meshes:
        assert m.mode == TRIANGLES
        out.indices += [i + len(out.positions) for i in m.indices]
        out.positions += m.positions
        out.normals += m.normals
        out.uvs += m.uvs
        out.colors += m.colors
    assert not out.colors or len(out.colors) == len(out.positions)
    return out


def painted(mesh, color):
    """The mesh with every vertex given the COLOR_0 `color`."""
    return Mesh(mesh.positions, mesh.normals, mesh.uvs, mesh.indices,
                [color] * len(mesh.positions), mesh.mode)


def rect(center, normal, up, width, height, uv_min=(0, 0), uv_max=(1, 1)):
    """A width x height rectangle facing `normal`, its height along `up`. The texture appears
    upright seen from the front: uv_min at the bottom-left corner, uv_max at the top-right."""
    n = normalize(normal)
    right = cross(normalize(up), n)
    up = cross(n, right)
    du, dv = scale(right, width / 2), scale(up, height / 2)
    (u0, v0), (u1, v1) = uv_min, uv_max
    corners = [((-1, -1), (u0, v1)), ((1, -1), (u1, v1)), ((1, 1), (u1, v0)), ((-1, 1), (u0, v0))]
    positions = [add(center, add(scale(du, a), scale(dv, b))) for (a, b), _ in corners]
    return Mesh(positions, [n] * 4, [uv for _, uv in corners], [0, 1, 2, 0, 2, 3])


# A box's six faces as (outward normal, up direction on that face).
BOX_FACES = [((1, 0, 0), (0, 1, 0)), ((-1, 0, 0), (0, 1, 0)), ((0, 1, 0), (0, 0, -1)),
             ((0, -1, 0), (0, 0, 1)), ((0, 0, 1), (0, 1, 0)), ((0, 0, -1), (0, 1, 0))]


def box(size=(2, 2, 2), face_colors=None, uv_min=(0, 0), uv_max=(1, 1)):
    """An axis-aligned box about the origin with outward faces, 4 vertices each (sharp edges, a
    whole texture per face). `face_colors` optionally gives each face, in BOX_FACES order, a
    COLOR_0."""

    def extent(axis):
        return sum(abs(a * s) for a, s in zip(axis, size))

    faces = []
    for k, (n, up) in enumerate(BOX_FACES):
        face = rect(scale(n, extent(n) / 2), n, up, extent(cross(up, n)), extent(up),
                    uv_min, uv_max)
        faces.append(painted(face, face_colors[k]) if face_colors else face)
    return merge(*faces)


def prism(side=1.0, length=1.0):
    """A triangular prism along Z: an equilateral triangle of `side` in the XY plane, apex up
    and its base on y = 0, extruded over z in [-length / 2, length / 2]. Flat faces, outward."""
    h = side * math.sqrt(3) / 2
    tri = [(-side / 2, 0.0), (side / 2, 0.0), (0.0, h)]
    z0, z1 = -length / 2, length / 2
    faces = [Mesh([(x, y, z1) for x, y in tri], [(0, 0, 1)] * 3, [(0, 0)] * 3, [0, 1, 2]),
             Mesh([(x, y, z0) for x, y in tri], [(0, 0, -1)] * 3, [(0, 0)] * 3, [0, 2, 1])]
    for k in range(3):
        (ax, ay), (bx, by) = tri[k], tri[(k + 1) % 3]
        n = normalize((by - ay, ax - bx, 0.0))
        quad = [(ax, ay, z1), (ax, ay, z0), (bx, by, z0), (bx, by, z1)]
        faces.append(Mesh(quad, [n] * 4, [(0, 0)] * 4, [0, 1, 2, 0, 2, 3]))
    return merge(*faces)


def ring_point(radius, angle, y=0.0):
    """The point at `angle` on a circle about +Y, counter-clockwise seen from above (from +X
    towards -Z)."""
    return (radius * math.cos(angle), y, -radius * math.sin(angle))


def uv_sphere(radius=1.0, segments=32, rings=16):
    """A sphere about the origin: `segments` slices around +Y, `rings` stacks from the north pole
    down. u runs once around eastwards and v from the north pole (0) to the south pole (1), so an
    equirectangular texture appears unmirrored. The pole rows keep one vertex per segment (each
    with its own u) and get one triangle per segment, not a degenerate quad."""
    positions, normals, uvs, indices, tangents = [], [], [], [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            angle = 2 * math.pi * j / segments
            n = ring_point(math.sin(theta), angle, math.cos(theta))
            positions.append(scale(n, radius))
            normals.append(n)
            uvs.append((j / segments, i / rings))
            # Along +u (eastwards); W = 1 makes the bitangent N x T point north, towards -v,
            # which is up in the image, as MikkTSpace gives it for glTF's UVs.
            tangents.append((-math.sin(angle), 0.0, -math.cos(angle), 1.0))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j  # (i, j); b below it, c below-right, d right.
            b, c, d = a + segments + 1, a + segments + 2, a + 1
            if i != rings - 1:
                indices += [a, b, c]
            if i != 0:
                indices += [a, c, d]
    return Mesh(positions, normals, uvs, indices, tangents=tangents)


def dome(radius=1.0, segments=48, rings=12):
    """The upper half of uv_sphere(): an open hemisphere over the XZ plane, outward-facing."""
    positions, normals, uvs, indices = [], [], [], []
    for i in range(rings + 1):
        theta = 0.5 * math.pi * i / rings
        for j in range(segments + 1):
            n = ring_point(math.sin(theta), 2 * math.pi * j / segments, math.cos(theta))
            positions.append(scale(n, radius))
            normals.append(n)
            uvs.append((j / segments, i / rings))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            b, c, d = a + segments + 1, a + segments + 2, a + 1
            indices += [a, b, c]
            if i != 0:
                indices += [a, c, d]
    return Mesh(positions, normals, uvs, indices)


def disc(radius=1.0, segments=32, y=0.0):
    """A TRIANGLE_FAN disc in the plane at height y, facing +Y: the centre, then the rim
    counter-clockwise seen from above, closed by repeating the first rim vertex."""
    angles = [2 * math.pi * j / segments for j in range(segments + 1)]
    positions = [(0.0, y, 0.0)] + [ring_point(radius, a, y) for a in angles]
    uvs = [(0.5, 0.5)] + [(0.5 + 0.5 * math.cos(a), 0.5 - 0.5 * math.sin(a)) for a in angles]
    return Mesh(positions, [(0, 1, 0)] * len(positions), uvs, list(range(len(positions))),
                mode=TRIANGLE_FAN)


def tube(radius=1.0, height=1.0, segments=32):
    """The open side of a cylinder on y in [0, height], facing outwards, as one TRIANGLE_STRIP
    that alternates top and bottom rim vertices once around (the seam vertices repeat)."""
    positions, normals, uvs = [], [], []
    for j in range(segments + 1):
        a = 2 * math.pi * j / segments
        for y, v in ((height, 0.0), (0.0, 1.0)):
            positions.append(ring_point(radius, a, y))
            normals.append(ring_point(1.0, a))
            uvs.append((j / segments, v))
    return Mesh(positions, normals, uvs, list(range(len(positions))), mode=TRIANGLE_STRIP)


def triangles(mesh):
    """The mesh's triangles as index triples, assembled as glTF 3.7.2.1 says for its mode."""
    v = mesh.indices
    if mesh.mode == TRIANGLES:
        return [tuple(v[i:i + 3]) for i in range(0, len(v), 3)]
    if mesh.mode == TRIANGLE_STRIP:
        return [(v[i], v[i + 1], v[i + 2]) if i % 2 == 0 else (v[i + 1], v[i], v[i + 2])
                for i in range(len(v) - 2)]
    return [(v[i], v[i + 1], v[0]) for i in range(1, len(v) - 1)]


def check_winding(mesh, name):
    """Fails unless every triangle is non-degenerate and winds counter-clockwise about its
    vertex normals, i.e. the normals point out of the front face."""
    for t in triangles(mesh):
        p = [mesh.positions[i] for i in t]
        n = cross(sub(p[1], p[0]), sub(p[2], p[0]))
        average = add(add(mesh.normals[t[0]], mesh.normals[t[1]]), mesh.normals[t[2]])
        if not dot(n, average) > 0:
            sys.exit(f"make-scenes: {name}: triangle {t} is degenerate or wound against its "
                     "normals")


# --- glTF writer ---------------------------------------------------------------------------------

UNSIGNED_BYTE, FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5121, 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
NEAREST, LINEAR, LINEAR_MIPMAP_LINEAR = 9728, 9729, 9987
REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT = 10497, 33071, 33648
LIGHTS = "KHR_lights_punctual"
EMISSIVE_STRENGTH = "KHR_materials_emissive_strength"
SPECULAR = "KHR_materials_specular"

# The order of the top-level properties in the written file.
TOP_LEVEL = ["asset", "extensionsUsed", "extensions", "scene", "scenes", "nodes", "cameras",
             "meshes", "skins", "animations", "materials", "textures", "samplers", "images",
             "accessors", "bufferViews", "buffers"]


class Gltf:
    """One glTF document being built: its JSON objects, and one binary buffer that `json_text`
    embeds as a data URI. Each method that makes a glTF object returns the object's index."""

    def __init__(self, description):
        self.doc = {"asset": {"version": "2.0", "generator": "glint scripts/make-scenes.py",
                              "extras": {"description": description}}}
        self.blob = bytearray()
        self.mesh_triangles = []  # Per mesh, for the summary.
        self.triangle_count = 0  # Over all mesh nodes (instances count again).

    def _add(self, kind, item):
        items = self.doc.setdefault(kind, [])
        items.append(item)
        return len(items) - 1

    def use(self, extension):
        """Lists `extension` in extensionsUsed (once)."""
        used = self.doc.setdefault("extensionsUsed", [])
        if extension not in used:
            used.append(extension)

    # Binary data.

    def _view(self, data, target):
        """A bufferView over `data`, appended to the buffer at a 4-byte aligned offset."""
        self.blob += bytes(-len(self.blob) % 4)
        view = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data),
                "target": target}
        self.blob += data
        return self._add("bufferViews", view)

    def _floats(self, vectors, with_bounds=False):
        """A float VEC2/VEC3/VEC4 accessor; with_bounds adds the min and max glTF requires for
        POSITION."""
        width = len(vectors[0])
        flat = [float(x) for v in vectors for x in v]
        accessor = {"bufferView": self._view(struct.pack(f"<{len(flat)}f", *flat), ARRAY_BUFFER),
                    "componentType": FLOAT, "count": len(vectors), "type": f"VEC{width}"}
        if with_bounds:
            accessor["min"] = [tidy(min(v[k] for v in vectors)) for k in range(width)]
            accessor["max"] = [tidy(max(v[k] for v in vectors)) for k in range(width)]
        return self._add("accessors", accessor)

    def _data(self, values, kind, target=None):
        """An accessor of float (kind "SCALAR", "VEC3", "VEC4", "MAT4") values, or of unsigned
        bytes for kind "UVEC4" (joint indices); target None for animation and skin data, which
        no bufferView target fits."""
        flat = [x for v in values for x in (v if isinstance(v, (list, tuple)) else [v])]
        if kind == "UVEC4":
            data, component, kind = struct.pack(f"<{len(flat)}B", *flat), UNSIGNED_BYTE, "VEC4"
        else:
            data, component = struct.pack(f"<{len(flat)}f", *map(float, flat)), FLOAT
        view = self._view(data, target)
        if target is None:
            del self.doc["bufferViews"][view]["target"]
        accessor = {"bufferView": view, "componentType": component, "count": len(values),
                    "type": kind}
        if kind == "SCALAR":  # Animation input times need their bounds.
            accessor["min"], accessor["max"] = [tidy(min(flat))], [tidy(max(flat))]
        return self._add("accessors", accessor)

    def _indices(self, indices):
        """A scalar index accessor: unsigned short when every index fits, else unsigned int."""
        short = max(indices) < 65535  # 65535 is the primitive-restart value; glTF forbids it.
        code, component = ("H", UNSIGNED_SHORT) if short else ("I", UNSIGNED_INT)
        data = struct.pack(f"<{len(indices)}{code}", *indices)
        return self._add("accessors", {"bufferView": self._view(data, ELEMENT_ARRAY_BUFFER),
                                       "componentType": component, "count": len(indices),
                                       "type": "SCALAR"})

    # Meshes and materials.

    def geometry(self, mesh, textured=False, with_tangents=False):
        """Stores a Mesh's arrays (its UVs only if `textured`, its tangents only if
        `with_tangents`); the returned primitive, without a material, can be used by several
        meshes, which then share the same accessors."""
        check_winding(mesh, f"the geometry at accessor {len(self.doc.get('accessors', []))}")
        attributes = {"POSITION": self._floats(mesh.positions, with_bounds=True),
                      "NORMAL": self._floats(mesh.normals)}
        if with_tangents:
            attributes["TANGENT"] = self._floats(mesh.tangents)
        if textured:
            attributes["TEXCOORD_0"] = self._floats(mesh.uvs)
        if mesh.colors:
            attributes["COLOR_0"] = self._floats(mesh.colors)
        primitive = {"attributes": attributes, "indices": self._indices(mesh.indices)}
        if mesh.mode != TRIANGLES:
            primitive["mode"] = mesh.mode
        return primitive

    def _triangles_in(self, primitive):
        """How many triangles a primitive assembles from its indices."""
        n = self.doc["accessors"][primitive["indices"]]["count"]
        return n // 3 if primitive.get("mode", TRIANGLES) == TRIANGLES else n - 2

    def mesh(self, name, *parts):
        """A mesh of one primitive per (geometry, material) pair."""
        primitives = [{**geometry, "material": material} for geometry, material in parts]
        self.mesh_triangles.append(sum(self._triangles_in(p) for p in primitives))
        return self._add("meshes", {"name": name, "primitives": primitives})

    def material(self, name, color, texture=None, emission=None, strength=1.0,
                 no_specular=False):
        """A diffuse material: base colour `color` (RGB) times the optional base colour texture,
        metallic 0 and roughness 1. `emission` is an emissiveFactor, scaled by `strength` through
        KHR_materials_emissive_strength. `no_specular` sets KHR_materials_specular's
        specularFactor to 0, which makes the surface purely Lambertian for any renderer."""
        pbr = {"baseColorFactor": [*tidy_all(color), 1.0]}
        if texture is not None:
            pbr["baseColorTexture"] = {"index": texture}
        pbr.update(metallicFactor=0.0, roughnessFactor=1.0)
        out = {"name": name, "pbrMetallicRoughness": pbr}
        extensions = {}
        if emission is not None:
            out["emissiveFactor"] = tidy_all(emission)
            if strength != 1.0:
                extensions[EMISSIVE_STRENGTH] = {"emissiveStrength": strength}
        if no_specular:
            extensions[SPECULAR] = {"specularFactor": 0.0}
        if extensions:
            out["extensions"] = extensions
            for e in extensions:
                self.use(e)
        return self._add("materials", out)

    def layered_material(self, name, color, metallic, roughness, **extensions):
        """A metallic-roughness material with KHR material extensions, each given as its name
        without the KHR_materials_ prefix and its JSON object: clearcoat={...}, sheen={...}."""
        pbr = {"baseColorFactor": [*tidy_all(color), 1.0], "metallicFactor": tidy(metallic),
               "roughnessFactor": tidy(roughness)}
        out = {"name": name, "pbrMetallicRoughness": pbr, "extensions": {}}
        for short, fields in extensions.items():
            self.use(f"KHR_materials_{short}")
            out["extensions"][f"KHR_materials_{short}"] = {k: tidy(v) if isinstance(v, float)
                                                           else v for k, v in fields.items()}
        return self._add("materials", out)

    def texture(self, uri, wrap=REPEAT, mag_filter=LINEAR, min_filter=LINEAR_MIPMAP_LINEAR):
        """A texture of the image file `uri` (relative to the .gltf) with its own sampler; the
        image is stored once however many textures use it."""
        images = self.doc.get("images", [])
        image = next((i for i, im in enumerate(images) if im["uri"] == uri), None)
        if image is None:
            image = self._add("images", {"uri": uri})
        sampler = self._add("samplers", {"magFilter": mag_filter, "minFilter": min_filter,
                                         "wrapS": wrap, "wrapT": wrap})
        return self._add("textures", {"sampler": sampler, "source": image})

    # Nodes, cameras and lights.

    def node(self, name, translation=None, rotation=None, scaling=None, **fields):
        """A node with an optional T/R/S transform; `fields` adds mesh, camera, children, matrix
        or extensions as glTF spells them."""
        out = {"name": name}
        for key, value in (("translation", translation), ("rotation", rotation),
                           ("scale", scaling)):
            if value is not None:
                out[key] = tidy_all(value)
        if "matrix" in fields:
            fields["matrix"] = tidy_all(fields["matrix"])
        out.update(fields)
        if "mesh" in fields:
            self.triangle_count += self.mesh_triangles[fields["mesh"]]
        return self._add("nodes", out)

    def perspective(self, name, yfov, aspect=None):
        """A perspective camera; yfov is vertical, in radians."""
        camera = {"yfov": tidy(yfov), "znear": 0.01}
        if aspect is not None:
            camera = {"aspectRatio": tidy(aspect), **camera}
        return self._add("cameras", {"name": name, "type": "perspective", "perspective": camera})

    def orthographic(self, name, xmag, ymag, zfar=100.0):
        """An orthographic camera seeing 2 xmag by 2 ymag."""
        return self._add("cameras", {"name": name, "type": "orthographic", "orthographic":
                                     {"xmag": xmag, "ymag": ymag, "zfar": zfar, "znear": 0.01}})

    def light(self, name, kind, color, intensity, **spot):
        """A KHR_lights_punctual light; `spot` takes innerConeAngle and outerConeAngle. Returns
        the node field that places it."""
        self.use(LIGHTS)
        light = {"name": name, "type": kind, "color": tidy_all(color), "intensity": intensity}
        if spot:
            light["spot"] = {k: tidy(v) for k, v in spot.items()}
        lights = self.doc.setdefault("extensions", {}).setdefault(LIGHTS, {"lights": []})["lights"]
        lights.append(light)
        return {LIGHTS: {"light": len(lights) - 1}}

    def scene(self, name, nodes):
        """A scene of the given root nodes; the first one made is the default."""
        self.doc.setdefault("scene", 0)
        return self._add("scenes", {"name": name, "nodes": nodes})

    # Skins and animations.

    def skinned(self, geometry, joints, weights):
        """The primitive `geometry` with one JOINTS_0 / WEIGHTS_0 set: per vertex four joint
        indices and four weights."""
        attributes = {**geometry["attributes"], "JOINTS_0": self._data(joints, "UVEC4",
                                                                       ARRAY_BUFFER),
                      "WEIGHTS_0": self._data(weights, "VEC4", ARRAY_BUFFER)}
        return {**geometry, "attributes": attributes}

    def skin(self, name, joints, inverse_binds):
        """A skin of the given joint nodes; inverse_binds are column-major 4x4 matrices."""
        return self._add("skins", {"name": name, "joints": joints,
                                   "inverseBindMatrices": self._data(inverse_binds, "MAT4")})

    def animation(self, name, channels):
        """channels: (node, path, interpolation, key times, values) each, one sampler each;
        CUBICSPLINE values are in-tangent, value, out-tangent per key, as glTF stores them."""
        samplers, targets = [], []
        for node, path, interpolation, times, values in channels:
            kind = "SCALAR" if path == "weights" else ("VEC4" if path == "rotation" else "VEC3")
            targets.append({"sampler": len(samplers), "target": {"node": node, "path": path}})
            samplers.append({"input": self._data(times, "SCALAR"),
                             "interpolation": interpolation,
                             "output": self._data(values, kind)})
        return self._add("animations", {"name": name, "channels": targets,
                                        "samplers": samplers})

    # Output.

    def json_text(self):
        """The document as JSON: the buffer embedded, the top-level keys in a fixed order."""
        self.blob += bytes(-len(self.blob) % 4)
        uri = "data:application/octet-stream;base64," + base64.b64encode(self.blob).decode()
        self.doc["buffers"] = [{"byteLength": len(self.blob), "uri": uri}]
        ordered = {k: self.doc[k] for k in TOP_LEVEL if k in self.doc}
        assert ordered.keys() == self.doc.keys(), set(self.doc) - set(TOP_LEVEL)
        return json.dumps(ordered, indent=1) + "\n"


# --- Textures ------------------------------------------------------------------------------------
# oiiotool arguments that draw each image (values are sRGB-encoded 8-bit, as glTF colour textures
# are). --nosoftwareattrib keeps the oiiotool version and command line out of the file.

UV_GRID_COLORS = ("topleft=1,0.25,0.2:topright=0.2,0.35,1:"
                  "bottomleft=1,0.9,0.2:bottomright=0.2,0.85,0.4")
TEXTURES = {
    # 8 x 8 grey squares, for floors that repeat it.
    "checker.png": ["--pattern", "checker:width=32:height=32:color1=0.8,0.8,0.8:"
                    "color2=0.3,0.3,0.3", "256x256", "3"],
    # The same with a gentler contrast, for the default scene's floor.
    "tiles.png": ["--pattern", "checker:width=32:height=32:color1=0.78,0.76,0.72:"
                  "color2=0.56,0.55,0.53", "256x256", "3"],
    # A 2:1 equirectangular grid whose colour shows where u and v are, for spheres.
    "uv_grid.png": ["--pattern", "fill:" + UV_GRID_COLORS, "256x128", "3",
                    "--pattern", "checker:width=16:height=16:color1=1,1,1:color2=0.45,0.45,0.45",
                    "256x128", "3", "--mul"],
    # 8 x 8 texels of a four-corner gradient: NEAREST shows each texel, and the corners tell
    # a mirrored copy from a repeated one.
    "gradient.png": ["--pattern", "fill:" + UV_GRID_COLORS, "8x8", "3"],
}


def make_textures(folder):
    """Draws every image in TEXTURES into `folder` with oiiotool."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, pattern in TEXTURES.items():
        command = ["oiiotool", "--nosoftwareattrib", *pattern, "-d", "uint8", "-o",
                   str(folder / name)]
        try:
            subprocess.run(command, check=True)
        except (OSError, subprocess.CalledProcessError) as e:
            sys.exit(f"make-scenes: could not draw {name} with oiiotool (OpenImageIO): {e}")


# --- Scenes --------------------------------------------------------------------------------------

Y = (0, 1, 0)


def cornell_box():
    """Mitsuba 3's Cornell box (see shared/references/cbox): the same room, boxes, materials,
    light and camera, plus a point light just below the ceiling light for glint's direct-lighting
    shader. Scene 1 leaves the point light out and matches the reference exactly.

    The point light sits a little in front of the light panel: behind its front edge it would
    leave the strip of ceiling that the camera sees through the 1 cm gap above that edge in the
    panel's shadow, a black line along the lamp."""
    g = Gltf("The Mitsuba 3 Cornell box, lit by its ceiling light and (in scene 0) a point light")
    white = g.material("white", (0.885809, 0.698859, 0.666422), no_specular=True)
    red = g.material("red", (0.570068, 0.0430135, 0.0443706), no_specular=True)
    green = g.material("green", (0.105421, 0.37798, 0.076425), no_specular=True)
    light = g.material("light", (0.885809, 0.698859, 0.666422), no_specular=True,
                       emission=(1.0, 0.7607168, 0.3673014), strength=18.387)
    # Each wall as (name, centre, normal into the room, up, material).
    walls = [("floor", (0, -1, 0), Y, (0, 0, -1), white),
             ("ceiling", (0, 1, 0), (0, -1, 0), (0, 0, 1), white),
             ("back", (0, 0, -1), (0, 0, 1), Y, white),
             ("red-wall", (-1, 0, 0), (1, 0, 0), Y, red),
             ("green-wall", (1, 0, 0), (-1, 0, 0), Y, green)]
    nodes = [g.node(name, mesh=g.mesh(name, (g.geometry(rect(c, n, up, 2, 2)), m)))
             for name, c, n, up, m in walls]
    box_mesh = g.mesh("box", (g.geometry(box()), white))
    nodes.append(g.node("small-box", (0.335, -0.7, 0.38), axis_angle(Y, -17), (0.3, 0.3, 0.3),
                        mesh=box_mesh))
    nodes.append(g.node("large-box", (-0.33, -0.4, -0.28), axis_angle(Y, 18.25),
                        (0.3, 0.61, 0.3), mesh=box_mesh))
    panel = rect((0, 0.99, 0.01), (0, -1, 0), (0, 0, 1), 0.46, 0.38)
    nodes.append(g.node("light", mesh=g.mesh("light", (g.geometry(panel), light))))
    camera = g.perspective("camera", 0.6860487863861751, 1.0)
    nodes.append(g.node("camera", (0, 0, 3.9), camera=camera))
    lamp = g.node("lamp", (0, 0.85, 0.35),
                  extensions=g.light("lamp", "point", (1.0, 0.85, 0.7), 4.0))
    g.scene("Cornell box with a lamp", nodes + [lamp])
    g.scene("Cornell box lit by its ceiling light only (the Mitsuba reference)", nodes)
    return g


def textured():
    """Texture sampling: a REPEAT checker floor with UVs 0..8, a MIRRORED_REPEAT panel and a
    CLAMP_TO_EDGE box (both NEAREST, UVs beyond [0, 1]), and a UV-mapped sphere; lit by a sun and
    a spot light."""
    g = Gltf("Texture wrap modes and filters under a sun and a spot light")
    checker = g.texture("textures/checker.png")
    grid = g.texture("textures/uv_grid.png")
    mirrored = g.texture("textures/gradient.png", MIRRORED_REPEAT, NEAREST, NEAREST)
    clamped = g.texture("textures/gradient.png", CLAMP_TO_EDGE, NEAREST, NEAREST)
    floor = rect((0, 0, 0), Y, (0, 0, -1), 16, 16, uv_max=(8, 8))
    panel = rect((-1.7, 1.2, -1.2), (0.35, 0, 1), Y, 1.8, 1.8, (-1, -1), (2, 2))
    cube = box(size=(1, 1, 1), uv_min=(-0.5, -0.5), uv_max=(1.5, 1.5))
    parts = [("floor", floor, checker), ("mirrored-panel", panel, mirrored),
             ("clamped-box", cube, clamped), ("sphere", uv_sphere(0.8), grid)]
    meshes = {name: g.mesh(name, (g.geometry(m, textured=True),
                                  g.material(name, (1, 1, 1), texture=t)))
              for name, m, t in parts}
    nodes = [g.node("floor", mesh=meshes["floor"]),
             g.node("mirrored-panel", mesh=meshes["mirrored-panel"]),
             g.node("clamped-box", (1.8, 0.5, -0.7), axis_angle(Y, 30), mesh=meshes["clamped-box"]),
             g.node("sphere", (0.1, 0.8, 0.4), mesh=meshes["sphere"])]
    camera_at = (0.6, 2.3, 6.2)
    nodes.append(g.node("camera", camera_at, look_at(camera_at, (0, 0.7, -0.3)),
                        camera=g.perspective("camera", 0.75, 16 / 9)))
    nodes.append(g.node("sun", rotation=look_at((-3, 6, 4), (0, 0, 0)),
                        extensions=g.light("sun", "directional", (1.0, 0.96, 0.9), 1.5)))
    spot_at = (3.0, 4.5, 3.5)
    nodes.append(g.node("spot", spot_at, look_at(spot_at, (1.0, 0.0, 1.2)),
                        extensions=g.light("spot", "spot", (0.6, 0.75, 1.0), 60.0,
                                           innerConeAngle=0.2, outerConeAngle=0.35)))
    g.scene("Textured", nodes)
    return g


# Six face colours for the vertex-coloured cube, in BOX_FACES order (+x, -x, +y, -y, +z, -z).
FACE_COLORS = [(0.9, 0.2, 0.15), (0.15, 0.8, 0.8), (0.2, 0.8, 0.2), (0.8, 0.2, 0.8),
               (0.2, 0.3, 0.9), (0.9, 0.85, 0.2)]


def multi_camera():
    """A scene graph to exercise transforms and camera selection: one vertex-coloured cube
    instanced four times below a root (TRS and matrix nodes, a non-uniform scale, rotations), a
    pedestal made of a TRIANGLE_STRIP side and a TRIANGLE_FAN top, and three cameras: "main"
    (first in depth-first order), "side" (below a non-uniformly scaled parent, which must not
    change the view) and the orthographic "top"."""
    g = Gltf("A node hierarchy with instancing, strips, fans and three cameras")
    cube = g.mesh("cube", (g.geometry(box(size=(1, 1, 1), face_colors=FACE_COLORS)),
                           g.material("vertex-colour", (1, 1, 1))))
    ground = g.mesh("ground", (g.geometry(rect((0, 0, 0), Y, (0, 0, -1), 8, 8)),
                               g.material("grey", (0.6, 0.6, 0.6))))
    pedestal = g.mesh("pedestal",
                      (g.geometry(tube(0.6, 0.8)), g.material("stone", (0.8, 0.7, 0.5))),
                      (g.geometry(disc(0.6, y=0.8)), g.material("blue", (0.3, 0.5, 0.85))))
    cubes = [g.node("cube-turned", (0, 0.5, 0), axis_angle(Y, 20), mesh=cube),
             g.node("cube-pillar", (0.2, 1.0, -1.4), scaling=(0.5, 2.0, 0.5), mesh=cube),
             g.node("cube-small", mesh=cube,
                    matrix=matrix((1.0, 0.25, 1.3), axis_angle(Y, 45), (0.5, 0.5, 0.5)))]
    on_top = g.node("cube-on-pedestal", (0, 1.2, 0), axis_angle((1, 0, 1), 35), (0.5, 0.5, 0.5),
                    mesh=cube)
    main_at, side_at, top_at = (3.2, 3.0, 6.0), (-6.0, 1.6, 1.5), (0, 8, 0)
    main = g.node("main", main_at, look_at(main_at, (0, 0.6, 0)),
                  camera=g.perspective("main", 0.7, 16 / 9))
    side = g.node("side", camera=g.perspective("side", 0.6, 16 / 9))
    side_rig = g.node("side-rig", side_at, look_at(side_at, (0, 0.7, 0)), (2.0, 0.5, 3.0),
                      children=[side])
    top = g.node("top", top_at, look_at(top_at, (0, 0, 0), up=(0, 0, -1)),
                 camera=g.orthographic("top", 4.0, 3.0))
    lamp = g.node("lamp", (2.0, 4.5, 3.0),
                  extensions=g.light("lamp", "point", (1.0, 0.95, 0.9), 40.0))
    children = [main,
                g.node("ground", mesh=ground),
                g.node("cubes", children=cubes,
                       matrix=matrix((-1.2, 0, 0), axis_angle(Y, -30))),
                g.node("pedestal", (1.6, 0, -0.2), mesh=pedestal, children=[on_top]),
                side_rig, top, lamp]
    g.scene("Multi-camera", [g.node("root", children=children)])
    return g


def default():
    """The README's showcase: coloured spheres and boxes and one glowing sphere on a checker
    floor, under a sun and a fill light. Quick at 1280x720 and 16 spp."""
    g = Gltf("glint's default scene: spheres and boxes on a checker floor")
    floor = rect((0, 0, 0), Y, (0, 0, -1), 160, 160, uv_max=(20, 20))  # Past the view's top.
    floor_mesh = g.mesh("floor", (g.geometry(floor, textured=True),
                                  g.material("floor", (1, 1, 1),
                                             texture=g.texture("textures/tiles.png"))))
    sphere, cube = g.geometry(uv_sphere()), g.geometry(box())
    nodes = [g.node("floor", mesh=floor_mesh)]
    # Spheres and boxes as (name, geometry, colour, translation, rotation about Y, size).
    shapes = [("red-sphere", sphere, (0.8, 0.1, 0.08), (0, 1, 0), 0, 1.0),
              ("blue-sphere", sphere, (0.1, 0.25, 0.8), (-1.9, 0.6, 0.9), 0, 0.6),
              ("gold-sphere", sphere, (0.9, 0.6, 0.15), (1.7, 0.5, 1.1), 0, 0.5),
              ("white-box", cube, (0.85, 0.85, 0.8), (2.0, 0.45, -1.2), 30, 0.45),
              ("green-box", cube, (0.2, 0.65, 0.25), (-3.0, 0.4, -1.6), -20, 0.4)]
    for name, geometry, color, at, angle, size in shapes:
        mesh = g.mesh(name, (geometry, g.material(name, color)))
        nodes.append(g.node(name, at, axis_angle(Y, angle), (size,) * 3, mesh=mesh))
    glow = g.mesh("glow", (sphere, g.material("glow", (0.05, 0.05, 0.05),
                                              emission=(1.0, 0.55, 0.2), strength=1.5)))
    nodes.append(g.node("glowing-sphere", (0.55, 0.25, 1.9), scaling=(0.25,) * 3, mesh=glow))
    camera_at = (0.0, 3.4, 7.5)
    nodes.append(g.node("camera", camera_at, look_at(camera_at, (0, 0.5, 0.2)),
                        camera=g.perspective("camera", 0.62, 16 / 9)))
    nodes.append(g.node("sun", rotation=look_at((-3, 7, 6), (0, 0, 0)),
                        extensions=g.light("sun", "directional", (1.0, 0.95, 0.85), 2.5)))
    nodes.append(g.node("fill", (4.0, 3.0, 5.0),
                        extensions=g.light("fill", "point", (0.75, 0.85, 1.0), 20.0)))
    g.scene("Default", nodes)
    return g


def layers():
    """The KHR material layers, one row each on a grid of spheres, seen from the front:
    clearcoat (top), sheen, anisotropy and iridescence (bottom), each over bases and with
    parameters that make it show. No lights: the studio or `--env` lights it. The spheres carry
    tangents along the latitudes and the UVs they come from (for importers that derive their
    own tangents), so anisotropy runs the same way in every renderer."""
    g = Gltf("glint's material layers: clearcoat, sheen, anisotropy, iridescence")
    sphere = g.geometry(uv_sphere(0.45, 48, 24), textured=True, with_tangents=True)
    red, blue, black, gold = (0.7, 0.04, 0.03), (0.05, 0.12, 0.5), (0.02, 0.02, 0.02), \
        (1.0, 0.77, 0.34)
    silver, grey = (0.92, 0.92, 0.92), (0.18, 0.18, 0.18)
    film = lambda ior, nm: {"iridescenceFactor": 1.0, "iridescenceIor": ior,  # noqa: E731
                            "iridescenceThicknessMinimum": nm, "iridescenceThicknessMaximum": nm}
    rows = [
        # Clearcoat: car paint (smooth coat, a delta lobe), rough coats, a half-weight coat.
        [("paint", red, 1.0, 0.45, {"clearcoat": {"clearcoatFactor": 1.0}}),
         ("coated-plastic", blue, 0.0, 0.6,
          {"clearcoat": {"clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.2}}),
         ("half-coat", black, 0.0, 0.8,
          {"clearcoat": {"clearcoatFactor": 0.5, "clearcoatRoughnessFactor": 0.05}}),
         ("satin-gold", gold, 1.0, 0.25,
          {"clearcoat": {"clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.5}})],
        # Sheen: velvets at three fibre roughnesses, and a sheen over a coat.
        [("velvet", (0.12, 0.01, 0.02), 0.0, 1.0,
          {"sheen": {"sheenColorFactor": [1.0, 0.3, 0.35], "sheenRoughnessFactor": 0.3}}),
         ("satin", black, 0.0, 0.9,
          {"sheen": {"sheenColorFactor": [0.3, 0.5, 1.0], "sheenRoughnessFactor": 0.6}}),
         ("dust", grey, 0.0, 1.0,
          {"sheen": {"sheenColorFactor": [1.0, 1.0, 1.0], "sheenRoughnessFactor": 1.0}}),
         ("coated-velvet", (0.02, 0.15, 0.03), 0.0, 1.0,
          {"sheen": {"sheenColorFactor": [0.6, 1.0, 0.4], "sheenRoughnessFactor": 0.5},
           "clearcoat": {"clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.1}})],
        # Anisotropy on brushed metal: none, along the tangent, stronger, and turned 45 degrees.
        [("brushed-0", silver, 1.0, 0.4, {"anisotropy": {"anisotropyStrength": 0.0}}),
         ("brushed-0.5", silver, 1.0, 0.4, {"anisotropy": {"anisotropyStrength": 0.5}}),
         ("brushed-0.9", silver, 1.0, 0.4, {"anisotropy": {"anisotropyStrength": 0.9}}),
         ("brushed-turned", silver, 1.0, 0.4,
          {"anisotropy": {"anisotropyStrength": 0.9, "anisotropyRotation": math.pi / 4}})],
        # Iridescence: films on a dark dielectric, on glossy black, and on two metals.
        [("soap", black, 0.0, 0.05, {"iridescence": film(1.33, 300.0)}),
         ("oil", black, 0.0, 0.2, {"iridescence": film(1.5, 550.0)}),
         ("anodized", silver, 1.0, 0.15, {"iridescence": film(1.8, 400.0)}),
         ("tempered", gold, 1.0, 0.3, {"iridescence": film(1.4, 650.0)})],
    ]
    nodes = []
    for row, spheres in enumerate(rows):
        for column, (name, color, metallic, roughness, ext) in enumerate(spheres):
            mesh = g.mesh(name, (sphere, g.layered_material(name, color, metallic, roughness,
                                                            **ext)))
            nodes.append(g.node(name, (1.05 * (column - 1.5), 1.05 * (1.5 - row), 0), mesh=mesh))
    nodes.append(g.node("camera", (0, 0, 9), camera=g.perspective("camera", 0.5, 1.0)))
    g.scene("Layers", nodes)
    return g


def tiled_floor(g, size, repeats):
    """A `size` x `size` floor node at y = 0 with tiles.png repeated `repeats` times each way."""
    floor = rect((0, 0, 0), Y, (0, 0, -1), size, size, uv_max=(repeats, repeats))
    material = g.material("floor", (1, 1, 1), texture=g.texture("textures/tiles.png"))
    return g.node("floor", mesh=g.mesh("floor", (g.geometry(floor, textured=True), material)))


def glass():
    """Light through matter, for the noise and appearance of transmission: on a tiled floor, a
    smooth glass sphere tinted green by absorption (KHR_materials_volume), a rough one, an amber
    cube, a thin window pane (transmission without a volume) in front of a red sphere, a thin
    glass dome over two small gold spheres, a dispersive flint prism and a translucent leaf
    panel (KHR_materials_diffuse_transmission). No lights: `--env` (the sky, a map) or the
    studio lights it."""
    g = Gltf("glint's glass: refraction, absorption and thin walls")
    nodes = [tiled_floor(g, 160, 20)]
    sphere, cube = g.geometry(uv_sphere(1.0, 64, 32)), g.geometry(box())

    def transmissive(name, color, roughness, volume=None, ior=1.5, double_sided=False):
        extensions = {"transmission": {"transmissionFactor": 1.0}, "ior": {"ior": ior}}
        if volume:
            extensions["volume"] = volume
        index = g.layered_material(name, color, 0.0, roughness, **extensions)
        if double_sided:
            g.doc["materials"][index]["doubleSided"] = True
        return index

    green_glass = transmissive("green-glass", (1, 1, 1), 0.0,
                               {"thicknessFactor": 1.0, "attenuationColor": [0.6, 0.9, 0.7],
                                "attenuationDistance": 1.5})
    frosted = transmissive("frosted-glass", (1, 1, 1), 0.3, {"thicknessFactor": 1.0})
    amber = transmissive("amber", (1, 1, 1), 0.05,
                         {"thicknessFactor": 0.6, "attenuationColor": [0.95, 0.55, 0.1],
                          "attenuationDistance": 0.4}, ior=1.55)
    pane = transmissive("window", (0.95, 1.0, 0.97), 0.0, double_sided=True)
    shapes = [("glass-sphere", sphere, green_glass, (-1.6, 0.8, 0.4), 0.8),
              ("frosted-sphere", sphere, frosted, (0.4, 0.7, -0.6), 0.7),
              ("amber-cube", cube, amber, (2.3, 0.4, 1.0), 0.4)]
    for name, geometry, material, at, size in shapes:
        nodes.append(g.node(name, at, scaling=(size,) * 3, mesh=g.mesh(name, (geometry, material))))
    window = rect((0, 0.9, 0), (0, 0, 1), Y, 1.6, 1.8)
    nodes.append(g.node("window", (2.4, 0, -1.4), axis_angle(Y, -25),
                        mesh=g.mesh("window", (g.geometry(window), pane))))
    nodes.append(g.node("red-sphere", (2.9, 0.5, -2.4), scaling=(0.5,) * 3,
                        mesh=g.mesh("red-sphere", (sphere, g.material("red", (0.8, 0.1, 0.08))))))
    nodes.append(g.node("dome", (-0.6, 0, 2.0), scaling=(0.75,) * 3,
                        mesh=g.mesh("dome", (g.geometry(dome()), pane))))
    gold = g.material("gold-olive", (0.75, 0.55, 0.1))
    for k, at in enumerate([(-0.85, 0.22, 2.05), (-0.35, 0.22, 1.9)]):
        nodes.append(g.node(f"olive-{k}", at, scaling=(0.22,) * 3,
                            mesh=g.mesh(f"olive-{k}", (sphere, gold))))
    # Dispersion: a flint-glass prism (KHR_materials_dispersion 1, an Abbe number of 20).
    flint = transmissive("flint", (1, 1, 1), 0.0, {"thicknessFactor": 1.0}, ior=1.65)
    g.doc["materials"][flint]["extensions"]["KHR_materials_dispersion"] = {"dispersion": 1.0}
    g.use("KHR_materials_dispersion")
    nodes.append(g.node("prism", (0.9, 0, 1.9), axis_angle(Y, 70),
                        mesh=g.mesh("prism", (g.geometry(prism(0.8, 1.0)), flint))))
    # Diffuse transmission: a leaf-green panel lit through from the sky behind it.
    leaf = g.layered_material("leaf", (0.25, 0.45, 0.1), 0.0, 0.6, diffuse_transmission={
        "diffuseTransmissionFactor": 0.5, "diffuseTransmissionColorFactor": [0.5, 0.9, 0.2]})
    g.doc["materials"][leaf]["doubleSided"] = True
    panel = rect((0, 0.7, 0), (0, 0, 1), Y, 1.0, 1.4)
    nodes.append(g.node("leaf", (-3.2, 0, -1.2), axis_angle(Y, 30),
                        mesh=g.mesh("leaf", (g.geometry(panel), leaf))))
    camera_at = (0.0, 3.0, 7.5)
    nodes.append(g.node("camera", camera_at, look_at(camera_at, (0.2, 0.6, 0.0)),
                        camera=g.perspective("camera", 0.62, 16 / 9)))
    g.scene("Glass", nodes)
    return g


def column(radius, height, rings, segments):
    """A capped cylinder on y in [0, height] with `rings` rows of quads up its side (so that a
    skin can bend it smoothly) and a flat cap on top, as one TRIANGLES mesh."""
    positions, normals, uvs, indices = [], [], [], []
    for i in range(rings + 1):
        y = height * i / rings
        for j in range(segments + 1):
            a = 2 * math.pi * j / segments
            positions.append(ring_point(radius, a, y))
            normals.append(ring_point(1.0, a))
            uvs.append((j / segments, 1 - i / rings))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j  # (i, j); b above it, c above-right, d right.
            b, c, d = a + segments + 1, a + segments + 2, a + 1
            indices += [a, d, c, a, c, b]
    side = Mesh(positions, normals, uvs, indices)
    cap = Mesh([(0.0, height, 0.0)] + [ring_point(radius, 2 * math.pi * j / segments, height)
                                       for j in range(segments)],
               [Y] * (segments + 1), [(0.5, 0.5)] * (segments + 1),
               [k for j in range(segments) for k in (0, 1 + j, 1 + (j + 1) % segments)])
    return merge(side, cap)


def animated():
    """An animation of every kind glint plays, for sequences and golden frames: a column bent and
    swayed by a three-joint skin (LINEAR rotations), a sphere that squashes by a morph target
    (CUBICSPLINE weights), a box that hops (STEP translation) and a point light that circles
    (LINEAR translation), all over 2 s, on a floor seen by a fixed camera."""
    g = Gltf("glint's animated scene: a skinned column, a morphing sphere, a hopping box")
    floor = rect((0, 0, 0), Y, (0, 0, -1), 12, 12)
    nodes = [g.node("floor", mesh=g.mesh("floor", (g.geometry(floor),
                                                   g.material("floor", (0.7, 0.7, 0.7)))))]

    # The column: joints at heights 0, 0.8 and 1.6, each vertex weighted between the two joints
    # nearest below and above it, so that the bend is smooth.
    height, joint_heights = 2.4, [0.0, 0.8, 1.6]
    shape = column(0.25, height, 24, 24)
    joints, weights = [], []
    for (_, y, _) in shape.positions:
        k = min(int(y / 0.8), 1)
        f = min(max((y - joint_heights[k]) / 0.8, 0.0), 1.0)
        if k == 1 and y > 1.6:
            joints.append((2, 0, 0, 0))
            weights.append((1.0, 0.0, 0.0, 0.0))
        else:
            joints.append((k, k + 1, 0, 0))
            weights.append((tidy(1 - f), tidy(f), 0.0, 0.0))
    column_mesh = g.mesh("column", (g.skinned(g.geometry(shape), joints, weights),
                                    g.material("column", (0.15, 0.4, 0.8))))
    base = g.node("column-base", (-1.2, 0, 0))
    middle = g.node("column-middle", (0, 0.8, 0))
    top = g.node("column-top", (0, 0.8, 0))
    g.doc["nodes"][base]["children"] = [middle]
    g.doc["nodes"][middle]["children"] = [top]
    # Bound with the joints up the mesh's own axis; the skeleton then stands at x = -1.2.
    skin = g.skin("column", [base, middle, top],
                  [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -y, 0, 1] for y in joint_heights])
    nodes += [base, g.node("column", mesh=column_mesh, skin=skin)]

    # The sphere squashes: its one target flattens it to half its height and widens it.
    sphere = uv_sphere(0.6, 32, 16)
    squash = [(0.3 * x, -0.5 * y - 0.3, 0.3 * z) for (x, y, z) in sphere.positions]
    primitive = g.geometry(sphere)
    primitive["targets"] = [{"POSITION": g._floats(squash, with_bounds=True)}]
    ball = g.mesh("ball", (primitive, g.material("ball", (0.8, 0.25, 0.1))))
    g.doc["meshes"][ball]["weights"] = [0.0]
    ball_node = g.node("ball", (1.3, 0.6, 0.2), mesh=ball)

    hop = g.node("box", (0.1, 0.5, -1.2), axis_angle(Y, 20), (0.5, 0.5, 0.5),
                 mesh=g.mesh("box", (g.geometry(box()), g.material("box", (0.85, 0.8, 0.3)))))
    lamp = g.node("lamp", (0, 3, 2.5), extensions=g.light("lamp", "point", (1, 0.9, 0.8), 25.0))
    nodes += [ball_node, hop, lamp]
    camera_at = (0.0, 2.6, 6.5)
    nodes.append(g.node("camera", camera_at, look_at(camera_at, (0, 0.9, 0)),
                        camera=g.perspective("camera", 0.65, 4 / 3)))
    g.scene("Animated", nodes)

    times = [0.0, 0.5, 1.0, 1.5, 2.0]
    bend = [axis_angle((0, 0, 1), a) for a in (0, 30, 0, -30, 0)]
    sway = [axis_angle((1, 0, 0), a) for a in (0, 12, 0, -12, 0)]
    # CUBICSPLINE weights: 0 -> 1 -> 0 with flat tangents (in, value, out per key).
    squash_keys = [0, 0, 0, 0, 1, 0, 0, 0, 0]
    circle = [(3 * math.sin(math.pi * t), 3, 2.5 * math.cos(math.pi * t)) for t in times]
    g.animation("dance", [
        (middle, "rotation", "LINEAR", times, bend),
        (top, "rotation", "LINEAR", times, bend),
        (base, "rotation", "LINEAR", times, sway),
        (ball_node, "weights", "CUBICSPLINE", [0.0, 1.0, 2.0], squash_keys),
        (hop, "translation", "STEP", [0.0, 0.5, 1.0, 1.5],
         [(0.1, 0.5, -1.2), (0.1, 1.1, -1.2), (0.1, 0.5, -1.2), (0.1, 0.8, -1.2)]),
        (lamp, "translation", "LINEAR", times, circle)])
    return g


def orchard():
    """Instancing (EXT_mesh_gpu_instancing): on a floor, one textured tree (a trunk and a
    crown) drawn 49 times on a grid under a parent node's turn, each copy turned and scaled, every
    fifth one mirrored, and a glowing lamp drawn three times above them (each copy an area light).
    glint stores each mesh once; the image must be that of the copies written out. No punctual
    lights: the lamps and `--env` light it."""
    g = Gltf("glint's orchard: one tree and one lamp, instanced")
    nodes = [tiled_floor(g, 40, 8)]
    trunk = box((0.2, 0.8, 0.2), uv_max=(1, 1))
    trunk.positions = [(x, y + 0.4, z) for (x, y, z) in trunk.positions]
    crown = uv_sphere(0.45, 24, 12)
    crown.positions = [(x, y + 1.1, z) for (x, y, z) in crown.positions]
    tree = g.mesh("tree", (g.geometry(trunk), g.material("bark", (0.35, 0.22, 0.12))),
                  (g.geometry(crown, textured=True, with_tangents=True),
                   g.material("leaves", (0.55, 0.9, 0.5), texture=g.texture(
                       "textures/uv_grid.png"))))
    translations, rotations, scales = [], [], []
    for k in range(49):
        i, j = k % 7, k // 7
        size = 0.7 + 0.05 * ((5 * k) % 7)
        translations.append((1.1 * (i - 3), 0.0, 1.1 * (j - 3)))
        rotations.append(axis_angle(Y, (37 * k) % 360))
        scales.append((-size if k % 5 == 0 else size, size * (0.9 + 0.04 * (k % 4)), size))
    g.use("EXT_mesh_gpu_instancing")

    def instancing(t, r, sc):
        return {"EXT_mesh_gpu_instancing": {"attributes": {
            "TRANSLATION": g._data([tidy_all(v) for v in t], "VEC3"),
            "ROTATION": g._data([tidy_all(v) for v in r], "VEC4"),
            "SCALE": g._data([tidy_all(v) for v in sc], "VEC3")}}}

    g.triangle_count += 48 * g.mesh_triangles[tree]
    orchard_node = g.node("orchard", (0.3, 0, 0), axis_angle(Y, 15), mesh=tree,
                          extensions=instancing(translations, rotations, scales))
    lamp = g.mesh("lamp", (g.geometry(box((0.6, 0.05, 0.6))),
                           g.material("lamp", (1, 1, 1), emission=(1.0, 0.85, 0.6), strength=25.0)))
    g.triangle_count += 2 * g.mesh_triangles[lamp]
    lamps = g.node("lamps", mesh=lamp, extensions=instancing(
        [(-2.0, 3.2, -1.0), (1.5, 3.4, 0.5), (0.0, 3.0, 2.5)],
        [axis_angle(Y, 0), axis_angle(Y, 30), axis_angle((1, 0, 0), 10)],
        [(1, 1, 1), (-1.2, 1, 0.8), (0.8, 1, 1.2)]))
    nodes += [orchard_node, lamps]
    camera_at = (0.0, 5.5, 8.5)
    nodes.append(g.node("camera", camera_at, look_at(camera_at, (0, 0.6, 0)),
                        camera=g.perspective("camera", 0.7, 16 / 9)))
    g.scene("Orchard", nodes)
    return g


SCENES = {"cornell_box.gltf": cornell_box, "textured.gltf": textured,
          "multi_camera.gltf": multi_camera, "default.gltf": default, "layers.gltf": layers,
          "animated.gltf": animated, "glass.gltf": glass, "orchard.gltf": orchard}


def main():
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent.parent / "scenes"
    make_textures(folder / "textures")
    for name, build in SCENES.items():
        scene = build()
        text = scene.json_text()
        (folder / name).write_text(text, encoding="utf-8")
        print(f"{folder / name}: {len(text)} bytes, {scene.triangle_count} triangles")


if __name__ == "__main__":
    main()
