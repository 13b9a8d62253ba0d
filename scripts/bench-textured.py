#!/usr/bin/env python3
"""Time to quality on a textured model under an HDR environment: glint against Cycles (issue 20).

A benchmark, never run in CI. It needs what scripts/bench-cbox.py needs (Blender's `bpy` and
`flip-evaluator` from PyPI) and a glTF sample model, by default DamagedHelmet from
../shared/gltf-samples. Run it with that Python:

    /tmp/cyc/bin/python scripts/bench-textured.py [MODEL.gltf] [--spp 64,256] [--runs 3]
        [--res 192] [--threads 2] [--reference-spp 2048] [--glint build/glint,/tmp/glint-old]

The environment is generated here (sky.hdr in the work directory): a blue sky brightening
towards the horizon, a grey ground and a sun of 4 degrees' radius that gives most of the light
(about 6 times the sky's irradiance), in glTF's equirectangular convention, which is Blender's.
Both renderers see the model from glint's automatic camera (compare-cycles.py puts it into
Blender), with no practical depth limit, a one-pixel box filter, no clamping and no denoising;
Cycles without adaptive sampling (compare-cycles.py's set_up_cycles).

The two renderers' converged images differ a little (their material models are not the same),
so each is measured against its own converged image: one render of --reference-spp. That
reference's own noise adds spp / reference_spp of the error of a render of spp samples (both
unbiased), which is taken out: MSE = measured / (1 + spp / reference_spp). Times are glint's
render stage (`--timings`) and Cycles' `bpy.ops.render.render` call less that call's time at
1 spp (the fastest of three), which is mostly syncing the scene and its textures, after an
untimed warm-up, renderers taking turns, seed = run. Efficiency is 1 / (MSE x seconds).
"""

import argparse
import importlib.util
import statistics
import tempfile
from pathlib import Path

import bpy
import numpy as np

HERE = Path(__file__).resolve().parent
MAX_BOUNCES = 1024  # As bench-cbox.py's.


def import_script(name):
    """A script of this directory as a module (its file name is not an identifier)."""
    spec = importlib.util.spec_from_file_location(name.replace("-", "_"), HERE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


bench_cbox = import_script("bench-cbox")
cc = bench_cbox.compare_cycles


def write_hdr(path, rgb):
    """A Radiance RGBE file (flat, not run-length encoded), rows top to bottom."""
    height, width, _ = rgb.shape
    peak = rgb.max(axis=2)
    mantissa, exponent = np.frexp(peak)
    scale = np.where(peak > 1e-32, mantissa * 256.0 / np.maximum(peak, 1e-32), 0.0)
    rgbe = np.zeros((height, width, 4), dtype=np.uint8)
    rgbe[..., :3] = np.clip(rgb * scale[..., None], 0, 255).astype(np.uint8)
    rgbe[..., 3] = np.where(peak > 1e-32, exponent + 128, 0).astype(np.uint8)
    with open(path, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n")
        f.write(f"-Y {height} +X {width}\n".encode())
        f.write(rgbe.tobytes())


def sky(width=1024, height=512):
    """The environment's radiance per texel: glTF +Y up, u = 1/2 facing +X (equirect.h)."""
    v = (np.arange(height) + 0.5) / height
    u = (np.arange(width) + 0.5) / width
    theta = np.pi * v[:, None]
    phi = 2 * np.pi * (u[None, :] - 0.5)
    d = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta) * np.ones_like(phi),
                  np.sin(theta) * np.sin(phi)], axis=-1)
    up = d[..., 1]
    zenith, horizon = np.array([0.25, 0.45, 0.9]), np.array([0.9, 0.95, 1.0])
    mix = np.clip(up, 0, 1)[..., None] ** 0.5
    rgb = np.where(up[..., None] > 0, horizon * (1 - mix) + zenith * mix, np.array([0.3, 0.28, 0.25]))
    sun = np.array([0.5, 0.6, -0.62])
    sun /= np.linalg.norm(sun)
    radius = np.radians(4.0)
    rgb = np.where((d @ sun)[..., None] > np.cos(radius), np.array([900.0, 800.0, 650.0]), rgb)
    return rgb.astype(np.float32)


def cycles_renderer(model, env, camera_exr, args, work):
    out = work / "cycles.exr"
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=str(model), export_import_convert_lighting_mode="COMPAT",
                              guess_original_bind_pose=False)
    for obj in [o for o in bpy.context.scene.objects if o.type == "CAMERA"]:
        bpy.data.objects.remove(obj)
    cc.give_default_material()
    cc.match_anisotropy(model)
    cc.match_absorption()
    cc.place_camera(cc.exr_attributes(camera_exr))

    scene = bpy.context.scene
    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    texture = nodes.new("ShaderNodeTexEnvironment")
    texture.image = bpy.data.images.load(str(env))
    texture.interpolation = "Linear"
    links.new(texture.outputs["Color"], nodes["Background"].inputs["Color"])
    scene.world = world
    cycles = cc.set_up_cycles(scene, args.res, args.threads, MAX_BOUNCES, MAX_BOUNCES, out)
    return bench_cbox.timed_cycles_render(cycles, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("model", nargs="?", type=Path,
                        default=HERE.parent.parent / "shared" / "gltf-samples" / "DamagedHelmet"
                        / "glTF" / "DamagedHelmet.gltf")
    parser.add_argument("--spp", default="64,256", help="comma-separated (default 64,256)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--res", type=int, default=192)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--reference-spp", type=int, default=2048)
    parser.add_argument("--glint", default=str(HERE.parent / "build" / "glint"),
                        help="comma-separated glint binaries (default build/glint)")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench-textured-"))
    env = work / "sky.hdr"
    write_hdr(env, sky())

    binaries = args.glint.split(",")
    renderers = [(f"glint {b}",
                  bench_cbox.glint_renderer(b, args, work / f"glint{i}.exr", args.model, env))
                 for i, b in enumerate(binaries)]
    # Cycles takes glint's camera from a first render's EXR header.
    renderers[0][1](1, 0)
    renderers.append((f"Cycles {bpy.app.version_string}",
                      cycles_renderer(args.model, env, work / "glint0.exr", args, work)))

    # What a Cycles render call costs besides sampling: taken off its times below.
    setup = {name: 0.0 for name, _ in renderers}
    cycles_name, cycles_render = renderers[-1]
    setup[cycles_name] = min(cycles_render(1, 0)[0] for _ in range(3))
    print(f"Cycles' render call at 1 spp: {setup[cycles_name]:.2f} s", flush=True)

    references = {}
    for name, render in renderers:
        seconds, image = render(args.reference_spp, 1000)
        references[name] = image
        print(f"reference {name}: {args.reference_spp} spp in {seconds:.1f} s, "
              f"mean {image.mean():.4f}", flush=True)

    print(f"\n# {args.model.name} under sky.hdr, {args.res}x{args.res}, {args.threads} threads, "
          f"{args.runs} runs, each against its own {args.reference_spp}-spp image\n")
    print("| renderer | spp | seconds, median (min-max) | MSE | efficiency 1/(MSE s) | "
          "vs first glint |")
    print("|---|---:|---|---:|---:|---:|")
    for spp in [int(s) for s in args.spp.split(",")]:
        for _, render in renderers:
            render(spp, 0)  # Warm-up.
        times = {name: [] for name, _ in renderers}
        errors = {name: [] for name, _ in renderers}
        for run in range(1, args.runs + 1):
            for name, render in renderers:
                seconds, image = render(spp, run)
                times[name].append(seconds - setup[name])
                measured = float(np.mean((image - references[name]) ** 2))
                errors[name].append(measured / (1.0 + spp / args.reference_spp))
        first = None
        for name, _ in renderers:
            seconds = statistics.median(times[name])
            error = statistics.mean(errors[name])
            efficiency = 1.0 / (error * seconds)
            first = first or efficiency
            print(f"| {name} | {spp} | {seconds:.3f} ({min(times[name]):.3f}-"
                  f"{max(times[name]):.3f}) | {error:.3g} | {efficiency:.3g} | "
                  f"{efficiency / first:.2f} |", flush=True)


if __name__ == "__main__":
    main()
