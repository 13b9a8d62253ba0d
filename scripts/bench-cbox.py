#!/usr/bin/env python3
"""Time to quality on the Cornell box: glint against Blender's Cycles and Mitsuba 3 (issue 20).

A benchmark, never run in CI. Each renderer draws shared/references/cbox (Mitsuba 3's built-in
Cornell box; its README.md gives the conventions) at the same resolution, samples per pixel and
thread count, with no practical depth limit, and each image's mean squared error over R, G, B
against cbox_reference.exr (Mitsuba 3.9.1, 8192 spp) is computed here. Efficiency is
1 / (MSE x seconds): halving the time or the error doubles it. It needs Blender's `bpy`, NVIDIA's
`flip-evaluator` (for compare-cycles.py, whose EXR reader this script uses) and Mitsuba 3 from
PyPI, and Debian's libllvm19 for Mitsuba's LLVM variant:

    python3 -m venv /tmp/cyc && /tmp/cyc/bin/pip install bpy==5.0.1 flip-evaluator mitsuba
    apt-get install libllvm19

Run it with that Python:

    /tmp/cyc/bin/python scripts/bench-cbox.py [--spp 64,256] [--runs 3] [--threads 2]
        [--res 256] [--glint build/glint,/tmp/glint-old]

- glint: `--env none --max-depth 1024`, its default box filter and sampler; the time is its
  render stage (`--timings`), without loading, BVH build and writing.
- Cycles: CPU, 1024 bounces of every kind, no adaptive sampling, no denoising, no clamping, a
  one-pixel box filter, no world (black), its default sampling pattern, and the light emitting
  from its front face only, as glTF's single-sided material does (Cycles' own emission is
  two-sided); the time is the `bpy.ops.render.render` call, which also syncs the scene and
  writes a small EXR.
- Mitsuba 3: `llvm_ad_rgb`, `mi.cornell_box()` (the reference's scene) with a box filter, the
  independent sampler and the `path` integrator with `max_depth` -1; the time is `mi.render`
  until its kernel has run.

For each spp every renderer first renders once untimed (Mitsuba compiles its kernel then; the
table gives that time), then the renderers take turns for --runs timed renders, seed = run.
The table gives the median seconds (min-max), the MSE averaged over the runs, and the efficiency
from those two, also as a ratio to the first --glint's. The reference's own noise adds about
spp / 8192 of the MSE. At a --res that divides 256 the reference is averaged over blocks of
pixels (with a box filter that is the same image); at any other, MSE is n/a.
"""

import argparse
import importlib.util
import os
import re
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import bpy
import numpy as np

HERE = Path(__file__).resolve().parent
MAX_BOUNCES = 1024  # Far more than any path survives Russian roulette in this box.


def import_compare_cycles():
    """compare-cycles.py as a module (its file name is not an identifier)."""
    spec = importlib.util.spec_from_file_location("compare_cycles", HERE / "compare-cycles.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


compare_cycles = import_compare_cycles()
read_exr_rgb = compare_cycles.read_exr_rgb


def glint_renderer(binary, args, out, model=None, env="none"):
    """A render function: `model` (default the Cornell box) under `env` with --res and --threads,
    returning the render stage's seconds and the image."""
    model = model or args.cbox / "cbox.gltf"

    def render(spp, seed):
        run = subprocess.run(
            [binary, "render", str(model), "--res", f"{args.res}x{args.res}",
             "--spp", str(spp), "--env", str(env), "--max-depth", str(MAX_BOUNCES), "--threads",
             str(args.threads), "--seed", str(seed), "--timings", "-o", str(out)],
            capture_output=True, text=True, check=True)
        # --timings' render stage (to the ms), not the wall time, which adds loading and writing.
        seconds = float(re.search(r"\brender ([\d.]+) s", run.stdout + run.stderr).group(1))
        return seconds, read_exr_rgb(out)

    return render


def cycles_renderer(args, work):
    out = work / "cycles.exr"
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=str(args.cbox / "cbox.gltf"),
                              export_import_convert_lighting_mode="COMPAT")
    scene = bpy.context.scene
    scene.camera = next(o for o in scene.objects if o.type == "CAMERA")
    emit_from_front(bpy.data.materials["light"])
    scene.world = None  # A black background, as glint's --env none.
    cycles = compare_cycles.set_up_cycles(scene, args.res, args.threads, MAX_BOUNCES, MAX_BOUNCES,
                                          out)
    return timed_cycles_render(cycles, out)


def timed_cycles_render(cycles, out):
    """A render function of the scene Blender holds: the render call's seconds and the image."""

    def render(spp, seed):
        cycles.samples = spp
        cycles.seed = seed
        start = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        seconds = time.perf_counter() - start
        return seconds, read_exr_rgb(out)

    return render


def emit_from_front(material):
    """The glTF light is single-sided; Cycles emits from both faces, which lights the ceiling
    just above it: emission is zeroed on back faces, and only front faces are sampled."""
    nodes, links = material.node_tree.nodes, material.node_tree.links
    strength = next(n for n in nodes if n.type == "BSDF_PRINCIPLED").inputs["Emission Strength"]
    front = nodes.new("ShaderNodeMath")
    front.operation = "SUBTRACT"  # 1 - Backfacing
    front.inputs[0].default_value = 1.0
    links.new(nodes.new("ShaderNodeNewGeometry").outputs["Backfacing"], front.inputs[1])
    scaled = nodes.new("ShaderNodeMath")
    scaled.operation = "MULTIPLY"
    scaled.inputs[1].default_value = strength.default_value
    links.new(front.outputs["Value"], scaled.inputs[0])
    links.new(scaled.outputs["Value"], strength)
    material.cycles.emission_sampling = "FRONT"


def mitsuba_renderer(args):
    """A render function and Mitsuba's version, or None twice, with the reason printed, when
    Mitsuba's LLVM variant cannot be loaded."""
    try:
        import drjit as dr
        import mitsuba as mi
        mi.set_variant("llvm_ad_rgb")
    except Exception as error:  # ImportError, or no LLVM library found at run time.
        print(f"bench-cbox: no Mitsuba 3, going on without it: {error}")
        return None, None
    # The calling thread counts as one of these.
    dr.set_thread_count(args.threads)
    description = mi.cornell_box()
    description["sensor"]["film"].update(width=args.res, height=args.res,
                                         rfilter={"type": "box"})
    description["sensor"]["sampler"] = {"type": "independent"}
    description["integrator"] = {"type": "path", "max_depth": -1}
    scene = mi.load_dict(description)

    def render(spp, seed):
        start = time.perf_counter()
        image = mi.render(scene, spp=spp, seed=seed)
        dr.eval(image)
        dr.sync_thread()  # The LLVM backend's kernels may still be running.
        seconds = time.perf_counter() - start
        return seconds, np.array(image)

    return render, mi.MI_VERSION


def reference_at(args, work):
    """The reference at --res (averaged over blocks of pixels), or None where that is not
    the same image."""
    copy = work / "reference.exr"  # read_exr_rgb writes beside its input: not into shared/.
    shutil.copy(args.cbox / "cbox_reference.exr", copy)
    reference = read_exr_rgb(copy)
    if reference.shape[0] % args.res:
        return None
    k = reference.shape[0] // args.res
    return reference.reshape(args.res, k, args.res, k, 3).mean(axis=(1, 3))


def mse(image, reference):
    error = float(np.mean((image - reference) ** 2))
    # A cheap guard against reading one image upside down: a flip moves the light's glow.
    if float(np.mean((image[::-1] - reference) ** 2)) < error:
        print("bench-cbox: the image is nearer the upside-down reference; rows flipped?")
    return error


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--spp", default="64,256", help="comma-separated (default 64,256)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--res", type=int, default=256, help="square image side (default 256)")
    parser.add_argument("--glint", action="append",
                        help="glint binaries, repeatable or comma-separated (default build/glint)")
    parser.add_argument("--cbox", type=Path, default=HERE.parent.parent / "shared" / "references"
                        / "cbox", help="the reference's folder")
    args = parser.parse_args()
    spps = [int(s) for s in args.spp.split(",")]
    glints = [g for option in args.glint or [str(HERE.parent / "build" / "glint")]
              for g in option.split(",")]

    with tempfile.TemporaryDirectory(prefix="bench-cbox-") as tmp:
        work = Path(tmp)
        renderers = {f"glint {g}": glint_renderer(g, args, work / f"glint{i}.exr")
                     for i, g in enumerate(glints)}
        renderers[f"Cycles {bpy.app.version_string}"] = cycles_renderer(args, work)
        mitsuba, mitsuba_version = mitsuba_renderer(args)
        if mitsuba:
            renderers[f"Mitsuba {mitsuba_version}"] = mitsuba
        reference = reference_at(args, work)

        results = {}  # (renderer, spp) -> warm-up seconds, [(seconds, MSE or None)]
        for spp in spps:
            for name, render in renderers.items():
                results[name, spp] = (render(spp, 0)[0], [])
            for run in range(1, args.runs + 1):
                for name, render in renderers.items():
                    seconds, image = render(spp, run)
                    error = None if reference is None else mse(image, reference)
                    results[name, spp][1].append((seconds, error))

    print(f"\n# Cornell box, {args.res}x{args.res}, {args.threads} threads, {args.runs} runs\n")
    print("| renderer | spp | seconds, median (min-max) | MSE | efficiency 1/(MSE s) | "
          "vs first glint | warm-up s |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for spp in spps:
        baseline = None
        for name in renderers:
            warm_up, runs = results[name, spp]
            seconds = [s for s, _ in runs]
            median = statistics.median(seconds)
            cells = ["n/a"] * 3
            if reference is not None:
                error = statistics.mean(e for _, e in runs)
                efficiency = 1.0 / (error * median)
                baseline = baseline or efficiency
                cells = [f"{error:.3g}", f"{efficiency:.3g}", f"{efficiency / baseline:.2f}"]
            print(f"| {name} | {spp} | {median:.3f} ({min(seconds):.3f}-{max(seconds):.3f}) | "
                  f"{' | '.join(cells)} | {warm_up:.3f} |")


if __name__ == "__main__":
    main()
