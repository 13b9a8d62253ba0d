#!/usr/bin/env python3
"""Renders glTF files with glint and with Blender's Cycles from the same camera and compares them.

A benchmark of appearance, not a test: it needs Blender's `bpy` and NVIDIA's `flip-evaluator`
from PyPI (`python3 -m venv /tmp/cyc && /tmp/cyc/bin/pip install bpy==5.0.1 flip-evaluator`) and
never runs in CI. Run it with that Python:

    /tmp/cyc/bin/python scripts/compare-cycles.py MODEL.gltf... [--spp 512] [--res 192]
        [--variant NAME] [--anim-time SECONDS]

Both renderers see a uniform white environment (glint `--env 1,1,1`, a white Cycles world),
8 bounces, a one-pixel box filter, no clamping, no denoising. glint renders first, to EXR; the
camera it used (its `glint:camera_to_world` and `glint:camera_projection` attributes) is put into
Blender, so an automatically framed model is seen from the same place. Blender imports the file
with its own glTF importer (lights in its "compatibility" units, W/sr for candela, as glint reads
them). For each model the script prints each channel's mean in both images, their relative
difference (over the whole image, and over the pixels where glint's camera rays hit the model,
which the white background does not dilute) and the mean LDR FLIP error of the display images (sRGB of the linear values clipped
to [0, 1]), and writes OUT/NAME.png: glint | Cycles | FLIP map.

Where Blender's import differs from glTF, the script puts it right in Blender: iridescence,
anisotropy, absorption, and glTF's thin walls (transmission without a volume), which Cycles'
Principled BSDF would refract as solid glass (`--solid-transmission` keeps the import).
"""

import argparse
import json
import math
import struct
import subprocess
import sys
import time
from pathlib import Path

import bpy
import flip_evaluator
import numpy as np
from mathutils import Matrix  # Blender's, importable once bpy is.

# glTF is +Y up; Blender's importer turns it to +Z up: (x, y, z) -> (x, -z, y).
Y_UP_TO_Z_UP = np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]], dtype=float)


def exr_attributes(path):
    """The glint:* header attributes of an EXR, as text."""
    out = subprocess.run(["iinfo", "-v", str(path)], capture_output=True, text=True, check=True)
    attributes = {}
    for line in out.stdout.splitlines():
        name, sep, value = line.strip().partition(": ")
        if sep and name.startswith("glint:"):
            attributes[name] = value.strip('"')
    return attributes


def read_exr(path, channels, suffix):
    """Three channels of an EXR as a float array, top row first: oiiotool copies them out as R,
    G, B (`channels` in its --ch syntax), since Blender cannot read glint's AOV channels."""
    copy = path.with_suffix(suffix)
    subprocess.run(["oiiotool", str(path), "--ch", channels, "-o", str(copy)], check=True)
    image = bpy.data.images.load(str(copy), check_existing=False)
    flat = np.array(image.pixels[:], dtype=np.float32)  # Loads the file; size is 0 until then.
    width, height = image.size
    bpy.data.images.remove(image)
    return flat.reshape(height, width, 4)[::-1, :, :3].copy()


def read_exr_rgb(path):
    return read_exr(path, "R,G,B", ".rgb.exr")


def read_exr_hits(path):
    """Where glint's camera rays hit the scene: its Z channel is finite there."""
    return np.isfinite(read_exr(path, "R=Z,G=Z,B=Z", ".z.exr")[:, :, 0])


def render_glint(glint, model, out, args):
    command = [glint, "render", str(model), "-o", str(out), "--res", f"{args.res}x{args.res}",
               "--spp", str(args.spp), "--env", "1,1,1", "--max-depth", "8", "--threads",
               str(args.threads), "--quiet"]
    if args.variant:
        command += ["--variant", args.variant]
    if args.anim_time is not None:
        command += ["--anim-time", str(args.anim_time)]
    start = time.perf_counter()
    subprocess.run(command, check=True)
    return time.perf_counter() - start


def place_camera(attributes):
    """A Blender camera with glint's view: same placement, field of view or magnification."""
    to_world = np.array([float(v) for v in attributes["glint:camera_to_world"].split()])
    to_world = to_world.reshape(4, 4).T  # Column-major in the file.
    lens = attributes["glint:camera_projection"].split()
    data = bpy.data.cameras.new("glint_view")
    data.sensor_fit = "VERTICAL"
    if lens[0] == "perspective":
        data.type = "PERSP"
        data.angle_y = float(lens[2])
    else:
        data.type = "ORTHO"
        data.ortho_scale = 2.0 * max(float(lens[2]), float(lens[4]))
    data.clip_start = 1e-3
    data.clip_end = 1e6
    camera = bpy.data.objects.new("glint_view", data)
    bpy.context.scene.collection.objects.link(camera)
    camera.matrix_world = Matrix((Y_UP_TO_Z_UP @ to_world).tolist())
    bpy.context.scene.camera = camera


def render_cycles(model, out, attributes, args):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    # guess_original_bind_pose off: the armature's rest pose is then the nodes' own transforms,
    # which is what glTF (and glint) draws when no animation plays.
    bpy.ops.import_scene.gltf(filepath=str(model), export_import_convert_lighting_mode="COMPAT",
                              guess_original_bind_pose=False)
    for obj in [o for o in bpy.context.scene.objects if o.type == "CAMERA"]:
        bpy.data.objects.remove(obj)
    pose(args.anim_time)
    give_default_material()
    add_thin_film(model)
    match_anisotropy(model)
    match_absorption()
    if args.thin_walls:
        make_thin_walls(model)
    if args.variant:
        set_variant(args.variant)
    place_camera(attributes)

    scene = bpy.context.scene
    world = bpy.data.worlds.new("white")
    world.use_nodes = True  # Still needed by Blender 5.0 to make the node tree.
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (1, 1, 1, 1)
    background.inputs["Strength"].default_value = 1.0
    scene.world = world

    cycles = set_up_cycles(scene, args.res, args.threads, 8, 64, out)
    cycles.samples = args.spp
    cycles.seed = 0
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    return time.perf_counter() - start


def set_up_cycles(scene, res, threads, bounces, transparent_bounces, out):
    """Cycles on the CPU as these scripts compare it with glint: up to `bounces` of every kind,
    no adaptive sampling, denoising, clamping or glossy filter, caustics on, a one-pixel box
    filter, res x res pixels, a fixed thread count, 32-bit EXR to `out`. Returns its settings."""
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.max_bounces = bounces
    for kind in ("diffuse", "glossy", "transmission", "volume"):
        setattr(cycles, f"{kind}_bounces", bounces)
    cycles.transparent_max_bounces = transparent_bounces
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0
    cycles.blur_glossy = 0.0
    cycles.caustics_reflective = True
    cycles.caustics_refractive = True
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    scene.render.resolution_x = scene.render.resolution_y = res
    scene.render.resolution_percentage = 100
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.render.film_transparent = False
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.filepath = str(out)
    return cycles


def pose(anim_time):
    """Blender's pose at glTF time `anim_time` (seconds) of the animation its importer made
    active (the file's first), or, with no time, the nodes' own transforms: the importer plays
    the first animation from its first frame unless the actions are removed."""
    scene = bpy.context.scene
    if anim_time is None:
        # Removing the actions leaves the pose they last set: bones are put back to their
        # rest (the nodes' transforms, as imported without guessing a bind pose).
        for obj in scene.objects:
            obj.animation_data_clear()
            if obj.data is not None and getattr(obj.data, "shape_keys", None):
                obj.data.shape_keys.animation_data_clear()
            if obj.pose is not None:
                for bone in obj.pose.bones:
                    bone.matrix_basis.identity()
        scene.frame_set(0)
        return
    # The importer keys glTF time t at frame t * fps (its default start, frame 0).
    frame = anim_time * scene.render.fps / scene.render.fps_base
    scene.frame_set(int(frame), subframe=frame - int(frame))


def give_default_material():
    """glTF's default material (white, metallic 1, roughness 1) where the file gives none:
    Blender's importer leaves such primitives without a material, which Cycles draws grey
    diffuse."""
    default = None
    for obj in bpy.context.scene.objects:
        if obj.type != "MESH" or any(m is not None for m in obj.data.materials):
            continue
        if default is None:
            default = bpy.data.materials.new("gltf_default")
            default.use_nodes = True
            bsdf = default.node_tree.nodes["Principled BSDF"]
            bsdf.inputs["Base Color"].default_value = (1, 1, 1, 1)
            bsdf.inputs["Metallic"].default_value = 1.0
            bsdf.inputs["Roughness"].default_value = 1.0
        if len(obj.data.materials) == 0:
            obj.data.materials.append(default)
        for k in range(len(obj.data.materials)):
            obj.data.materials[k] = default


def gltf_json(model):
    """The JSON of a .gltf or .glb file."""
    data = model.read_bytes()
    if data[:4] != b"glTF":
        return json.loads(data)
    length, kind = struct.unpack_from("<II", data, 12)
    assert kind == 0x4E4F534A, f"{model}: the first GLB chunk is not JSON"
    return json.loads(data[20:20 + length])


def blender_material(document, index):
    """The Blender material the importer made of glTF material `index`: named as in the file,
    or Material_<index>, with Blender's .001, .002 ... on the second and later of one name."""
    def name_of(k):
        return document["materials"][k].get("name", f"Material_{k}")

    name = name_of(index)
    repeats = sum(1 for k in range(index) if name_of(k) == name)
    return bpy.data.materials.get(name if repeats == 0 else f"{name}.{repeats:03d}")


def add_thin_film(model):
    """KHR_materials_iridescence into Cycles' Principled thin film, which Blender's importer
    leaves out: the film's IOR, and its thickness (the thickness texture's G between the
    minimum and maximum, when the texture is an external file on TEXCOORD_0, else the maximum).
    Cycles has no film weight, so iridescenceFactor and iridescenceTexture are taken as 1."""
    document = gltf_json(model)
    for index, material in enumerate(document.get("materials", [])):
        film = material.get("extensions", {}).get("KHR_materials_iridescence")
        if not film or film.get("iridescenceFactor", 0.0) == 0.0:
            continue
        blender = blender_material(document, index)
        if blender is None:
            print(f"compare-cycles: {model.name}: no Blender material for material {index}")
            continue
        if film.get("iridescenceFactor", 0.0) != 1.0 or "iridescenceTexture" in film:
            print(f"compare-cycles: {model.name}: material {index}'s iridescence weight is "
                  "taken as 1 in Cycles")
        nodes, links = blender.node_tree.nodes, blender.node_tree.links
        principled = next(n for n in nodes if n.type == "BSDF_PRINCIPLED")
        principled.inputs["Thin Film IOR"].default_value = film.get("iridescenceIor", 1.3)
        low = film.get("iridescenceThicknessMinimum", 100.0)
        high = film.get("iridescenceThicknessMaximum", 400.0)
        principled.inputs["Thin Film Thickness"].default_value = high
        texture = film.get("iridescenceThicknessTexture")
        if texture is None:
            continue
        image = document["images"][document["textures"][texture["index"]]["source"]]
        if "uri" not in image or image["uri"].startswith("data:") or texture.get("texCoord", 0):
            print(f"compare-cycles: {model.name}: material {index}'s thickness texture is "
                  "not read; the maximum thickness is used")
            continue
        node = nodes.new("ShaderNodeTexImage")
        node.image = bpy.data.images.load(str(model.parent / image["uri"]))
        node.image.colorspace_settings.name = "Non-Color"
        separate = nodes.new("ShaderNodeSeparateColor")
        to_thickness = nodes.new("ShaderNodeMapRange")
        to_thickness.inputs["To Min"].default_value = low
        to_thickness.inputs["To Max"].default_value = high
        links.new(node.outputs["Color"], separate.inputs["Color"])
        links.new(separate.outputs["Green"], to_thickness.inputs["Value"])
        links.new(to_thickness.outputs["Result"], principled.inputs["Thin Film Thickness"])


def match_absorption():
    """KHR_materials_volume's absorption in Cycles' terms. The extension's Beer-Lambert
    coefficient is -ln(attenuationColor) / attenuationDistance; Blender's importer makes a Volume
    Absorption node of colour attenuationColor and density 1 / attenuationDistance, which Cycles
    reads as (1 - colour) density, absorbing less. The same coefficient comes from colour
    1 + ln(c) / k and density k / distance, with k the largest -ln(c) (keeping colour in [0, 1])."""
    for material in bpy.data.materials:
        if not material.node_tree:
            continue
        for node in material.node_tree.nodes:
            if node.bl_idname != "ShaderNodeVolumeAbsorption":
                continue
            color = [max(float(c), 1e-30) for c in node.inputs["Color"].default_value[:3]]
            k = max(-math.log(c) for c in color)
            if k > 0.0:
                node.inputs["Color"].default_value = [*(1.0 + math.log(c) / k for c in color), 1.0]
                node.inputs["Density"].default_value *= k


def input_source(links, socket):
    """What feeds a node input: the output socket linked to it, or its constant value."""
    return socket.links[0].from_socket if socket.is_linked else socket.default_value


def feed(links, source, socket):
    """Connects `source` (an output socket or a constant, as input_source gives) to `socket`."""
    if hasattr(source, "node"):
        links.new(source, socket)
    else:
        socket.default_value = source


def make_thin_walls(model):
    """glTF's thin walls (KHR_materials_transmission without a volume) in Cycles, whose Principled
    transmission always refracts as if the mesh were solid glass. The extension's material is
    mix(mix(specular over diffuse, specular over straight transmission, T), metal, M); here the
    Principled BSDF keeps the opaque part, with transmission 0 and metallic M / (1 - (1 - M) T)
    so that its metal keeps weight M, and is mixed by (1 - M) T with a thin wall made of a
    Glossy BSDF (weighted by Schlick's Fresnel of the IOR, as glTF's specular layer) over a
    Transparent BSDF of the base
    colour. Cycles' Transparent BSDF is smooth, so rough thin walls, which glTF spreads by the
    GGX lobe mirrored through the surface, pass light unspread here (with a message)."""
    document = gltf_json(model)
    for index, material in enumerate(document.get("materials", [])):
        extensions = material.get("extensions", {})
        transmission = extensions.get("KHR_materials_transmission")
        volume = extensions.get("KHR_materials_volume", {})
        if not transmission or volume.get("thicknessFactor", 0.0) > 0.0:
            continue
        blender = blender_material(document, index)
        if blender is None:
            print(f"compare-cycles: {model.name}: no Blender material for material {index}")
            continue
        nodes, links = blender.node_tree.nodes, blender.node_tree.links
        principled = next(n for n in nodes if n.type == "BSDF_PRINCIPLED")
        output = next(n for n in nodes if n.type == "OUTPUT_MATERIAL" and n.is_active_output)
        pbr = material.get("pbrMetallicRoughness", {})
        if pbr.get("roughnessFactor", 1.0) > 0.0:  # A roughness texture scales the factor.
            print(f"compare-cycles: {model.name}: material {index}'s thin wall is rough in "
                  "glTF, smooth in Cycles")
        inputs = principled.inputs
        weight = input_source(links, inputs["Transmission Weight"])
        metallic = input_source(links, inputs["Metallic"])
        alpha = input_source(links, inputs["Alpha"])
        for name in ("Transmission Weight", "Metallic", "Alpha"):
            for link in list(inputs[name].links):
                links.remove(link)
        inputs["Transmission Weight"].default_value = 0.0
        inputs["Alpha"].default_value = 1.0

        def math(operation, a, b):
            node = nodes.new("ShaderNodeMath")
            node.operation = operation
            feed(links, a, node.inputs[0])
            feed(links, b, node.inputs[1])
            return node.outputs[0]

        # b = (1 - M) T, the thin wall's weight; the Principled's metallic M / max(1 - b, tiny).
        wall_weight = math("MULTIPLY", math("SUBTRACT", 1.0, metallic), weight)
        feed(links, math("DIVIDE", metallic,
                         math("MAXIMUM", math("SUBTRACT", 1.0, wall_weight), 1e-6)),
             inputs["Metallic"])

        # Schlick's Fresnel of the IOR's f0 at |cos| of the view, as glTF's specular layer has it
        # on both sides of a thin wall (Cycles' Fresnel node uses 1 / IOR on back faces).
        ior = inputs["IOR"].default_value
        geometry = nodes.new("ShaderNodeNewGeometry")
        cosine = nodes.new("ShaderNodeVectorMath")
        cosine.operation = "DOT_PRODUCT"
        links.new(geometry.outputs["Incoming"], cosine.inputs[0])
        normal = inputs["Normal"].links[0].from_socket if inputs["Normal"].is_linked \
            else geometry.outputs["Normal"]
        links.new(normal, cosine.inputs[1])
        f0 = ((ior - 1.0) / (ior + 1.0)) ** 2
        grazing = math("POWER", math("SUBTRACT", 1.0,
                                     math("MINIMUM", math("ABSOLUTE", cosine.outputs["Value"], 0.0),
                                          1.0)), 5.0)
        fresnel = math("MULTIPLY_ADD", grazing, 1.0 - f0)
        fresnel.node.inputs[2].default_value = f0
        glossy = nodes.new("ShaderNodeBsdfAnisotropic")  # Blender's Glossy BSDF.
        glossy.distribution = "GGX"
        glossy.inputs["Color"].default_value = (1, 1, 1, 1)
        feed(links, input_source(links, inputs["Roughness"]), glossy.inputs["Roughness"])
        through = nodes.new("ShaderNodeBsdfTransparent")
        feed(links, input_source(links, inputs["Base Color"]), through.inputs["Color"])
        if inputs["Normal"].is_linked:
            links.new(inputs["Normal"].links[0].from_socket, glossy.inputs["Normal"])
        wall = nodes.new("ShaderNodeMixShader")
        links.new(fresnel, wall.inputs["Fac"])
        links.new(through.outputs["BSDF"], wall.inputs[1])
        links.new(glossy.outputs["BSDF"], wall.inputs[2])

        surface = nodes.new("ShaderNodeMixShader")
        feed(links, wall_weight, surface.inputs["Fac"])
        links.new(principled.outputs["BSDF"], surface.inputs[1])
        links.new(wall.outputs["Shader"], surface.inputs[2])
        # The alpha (blend or mask) the importer gave the Principled covers the whole material.
        cut = nodes.new("ShaderNodeMixShader")
        feed(links, alpha, cut.inputs["Fac"])
        links.new(nodes.new("ShaderNodeBsdfTransparent").outputs["BSDF"], cut.inputs[1])
        links.new(surface.outputs["Shader"], cut.inputs[2])
        links.new(cut.outputs["Shader"], output.inputs["Surface"])


def match_anisotropy(model):
    """KHR_materials_anisotropy in Cycles' terms. Blender's importer passes anisotropyStrength
    straight to the Principled BSDF's Anisotropic input, but the two stretch the lobe
    differently: glTF widens it to mix(alpha, 1, strength^2) along the direction and keeps alpha
    across, Cycles divides and multiplies alpha by sqrt(1 - Anisotropic). The same two widths
    come from Roughness (ax ay)^(1/4) and Anisotropic 1 - ay / ax. The direction follows the
    UV tangents, as glint's does (the importer leaves Cycles' default, radial about the
    object's Z axis, without an anisotropy texture). Only constant roughness and strength can
    be matched; the others are left as imported, with a message."""
    document = gltf_json(model)
    for index, material in enumerate(document.get("materials", [])):
        anisotropy = material.get("extensions", {}).get("KHR_materials_anisotropy")
        if not anisotropy:
            continue
        blender = blender_material(document, index)
        pbr = material.get("pbrMetallicRoughness", {})
        if blender is None or "anisotropyTexture" in anisotropy or \
                "metallicRoughnessTexture" in pbr:
            print(f"compare-cycles: {model.name}: material {index}'s anisotropy is as Blender "
                  "imports it")
            continue
        alpha = pbr.get("roughnessFactor", 1.0) ** 2
        strength = anisotropy.get("anisotropyStrength", 0.0)
        along = alpha + (1.0 - alpha) * strength * strength
        principled = next(n for n in blender.node_tree.nodes if n.type == "BSDF_PRINCIPLED")
        principled.inputs["Roughness"].default_value = (along * alpha) ** 0.25
        principled.inputs["Anisotropic"].default_value = 1.0 - alpha / along
        tangent = blender.node_tree.nodes.new("ShaderNodeTangent")
        tangent.direction_type = "UV_MAP"
        tangent.uv_map = "UVMap"
        blender.node_tree.links.new(tangent.outputs["Tangent"], principled.inputs["Tangent"])


def set_variant(name):
    """Switches the imported materials to a KHR_materials_variants variant, by name."""
    scene = bpy.context.scene
    variants = [v.name for v in scene.gltf2_KHR_materials_variants_variants]
    if name not in variants:
        sys.exit(f"compare-cycles: no variant '{name}' in Blender's import ({variants})")
    scene.gltf2_active_variant = variants.index(name)
    bpy.ops.scene.gltf2_display_variant()


def srgb(linear):
    clipped = np.clip(linear, 0.0, 1.0)
    return np.where(clipped <= 0.0031308, 12.92 * clipped,
                    1.055 * np.power(clipped, 1 / 2.4) - 0.055).astype(np.float32)


def write_side_by_side(path, glint_rgb, cycles_rgb, flip_map):
    """glint | Cycles | FLIP, as one sRGB PNG, through Blender's image writer."""
    strip = np.concatenate([srgb(glint_rgb), srgb(cycles_rgb), flip_map.astype(np.float32)], 1)
    height, width = strip.shape[:2]
    rgba = np.ones((height, width, 4), dtype=np.float32)
    rgba[:, :, :3] = strip[::-1]
    image = bpy.data.images.new("side_by_side", width, height)
    image.colorspace_settings.name = "Non-Color"  # The values are display values already.
    image.pixels[:] = rgba.ravel()
    image.filepath_raw = str(path)
    image.file_format = "PNG"
    image.save()
    bpy.data.images.remove(image)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("models", nargs="+", type=Path)
    parser.add_argument("--spp", type=int, default=512)
    parser.add_argument("--res", type=int, default=192)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--variant", help="a KHR_materials_variants name, for both renderers")
    parser.add_argument("--anim-time", type=float,
                        help="seconds into the file's first animation, for both renderers "
                             "(default: no animation, the nodes' own transforms)")
    parser.add_argument("--solid-transmission", dest="thin_walls", action="store_false",
                        help="leave glTF's thin walls as Blender imports them (solid glass in "
                             "Cycles) instead of building thin walls")
    parser.add_argument("--glint", default=str(Path(__file__).parent.parent / "build" / "glint"))
    parser.add_argument("--out", type=Path, default=Path("build/compare-cycles"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    print(f"# glint vs Cycles {bpy.app.version_string}: {args.res}x{args.res}, {args.spp} spp, "
          f"--env 1,1,1, 8 bounces, {args.threads} threads")
    print("| model | glint mean R G B | Cycles mean R G B | worst channel | on the model "
          "(its share of the image) | FLIP | glint s | Cycles s |")
    print("|---|---|---|---|---|---|---|---|")
    worst = []
    for model in args.models:
        name = model.stem + (f"-{args.variant}" if args.variant else "") + \
            (f"-t{args.anim_time:g}" if args.anim_time is not None else "")
        glint_exr = args.out / f"{name}.glint.exr"
        cycles_exr = args.out / f"{name}.cycles.exr"
        glint_seconds = render_glint(args.glint, model, glint_exr, args)
        cycles_seconds = render_cycles(model, cycles_exr, exr_attributes(glint_exr), args)
        glint_rgb = read_exr_rgb(glint_exr)
        cycles_rgb = read_exr_rgb(cycles_exr)
        glint_mean = glint_rgb.reshape(-1, 3).mean(0)
        cycles_mean = cycles_rgb.reshape(-1, 3).mean(0)
        relative = np.abs(glint_mean - cycles_mean) / np.maximum(cycles_mean, 1e-6)
        hits = read_exr_hits(glint_exr)
        glint_model = glint_rgb[hits].mean(0)
        cycles_model = cycles_rgb[hits].mean(0)
        model_relative = np.abs(glint_model - cycles_model) / np.maximum(cycles_model, 1e-6)
        flip_map, flip_mean, _ = flip_evaluator.evaluate(srgb(cycles_rgb), srgb(glint_rgb), "LDR")
        write_side_by_side(args.out / f"{name}.png", glint_rgb, cycles_rgb, flip_map)
        worst.append((name, float(relative.max()), float(flip_mean), float(model_relative.max())))

        def triple(v):
            return " ".join(f"{x:.4f}" for x in v)

        print(f"| {name} | {triple(glint_mean)} | {triple(cycles_mean)} | "
              f"{100 * relative.max():.2f} % | {100 * model_relative.max():.2f} % "
              f"({100 * hits.mean():.0f} %) | {flip_mean:.4f} | {glint_seconds:.1f} | "
              f"{cycles_seconds:.1f} |", flush=True)
    failing = [w for w in worst if w[1] > 0.03 or w[2] > 0.08]
    print(f"\n{len(worst) - len(failing)} of {len(worst)} within 3 % per channel and FLIP 0.08"
          + ("" if not failing else ": outside are " + ", ".join(w[0] for w in failing)))
    on_model = [w for w in worst if w[3] > 0.03]
    print(f"{len(worst) - len(on_model)} of {len(worst)} within 3 % per channel on the model's "
          "pixels alone" + ("" if not on_model else ": outside are " +
                            ", ".join(w[0] for w in on_model)))


if __name__ == "__main__":
    main()
