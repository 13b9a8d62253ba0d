#!/usr/bin/env python3
"""Animation sequences: frames per second and where a frame's time goes (pose, BVH update,
render), with the BVH refitted, rebuilt, or chosen per frame (--bvh-update auto), and whether
memory grows with the frame count. Renders each scene's sequence once per mode, the modes in
turn, --repeat times, and prints a Markdown table of medians (spread in brackets).

The default scenes are a generated field of skinned columns (make-bench-skinned.py, about 1M
triangles, every vertex moving) and any of CesiumMan, Fox and CesiumMilkTruck (only its wheels
move) found in ../shared/gltf-samples.
A benchmark, not a test: it is never run by CI.

usage: bench-sequence.py GLINT_BINARY WORK_DIR [--frames 0-47] [--res 256x256] [--spp 4]
                         [--repeat 3] [--threads N] [--scene FILE ...]
"""

import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = os.path.join(HERE, "..", "..", "shared", "gltf-samples")
MODES = ["refit", "rebuild", "auto"]


def run(glint, scene, out_dir, mode, args):
    """One sequence: its stage seconds, wall seconds, builds, refits and per-frame peak MiB."""
    pattern = os.path.join(out_dir, f"{mode}_####.png")
    cmd = [glint, "render", scene, "-o", pattern, "--frames", args.frames, "--res", args.res,
           "--spp", str(args.spp), "--bvh-update", mode, "--timings"]
    if args.threads:
        cmd += ["--threads", str(args.threads)]
    done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    stages = {name: float(sec) for name, sec in
              re.findall(r"(\w+) ([0-9.]+) s", done.stdout.split("stages:")[1])}
    builds = re.search(r"BVH built (\w+)(?: times)? and refitted (\w+)", done.stdout)
    placed = re.search(r"([0-9.]+) of (\d+) mesh instances placed again", done.stdout)
    peaks = [int(m) for m in re.findall(r"peak memory (\d+) MiB", done.stdout)]
    count = {"once": 1, "twice": 2}
    return {"stages": stages, "wall": sum(stages.values()), "peaks": peaks,
            "builds": count.get(builds.group(1)) or int(builds.group(1)),
            "refits": count.get(builds.group(2)) or int(builds.group(2)),
            "placed": f"{placed.group(1)} of {placed.group(2)}"}


def median_text(values, scale=1.0, digits=1):
    m = statistics.median(values) * scale
    lo, hi = min(values) * scale, max(values) * scale
    return f"{m:.{digits}f} [{lo:.{digits}f}-{hi:.{digits}f}]"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("glint")
    parser.add_argument("work_dir")
    parser.add_argument("--frames", default="0-47")
    parser.add_argument("--res", default="256x256")
    parser.add_argument("--spp", type=int, default=4)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--triangles", default="1e6", help="of the generated skinned field")
    parser.add_argument("--scene", action="append", help="instead of the default scenes")
    args = parser.parse_args()
    os.makedirs(args.work_dir, exist_ok=True)
    first, last = (int(f) for f in args.frames.split("-"))
    frames = last - first + 1

    scenes = args.scene
    if not scenes:
        field = os.path.join(args.work_dir, "skinned_field.gltf")
        if not os.path.exists(field):
            subprocess.run([sys.executable, os.path.join(HERE, "make-bench-skinned.py"),
                            args.triangles, field], check=True, stdout=subprocess.DEVNULL)
        scenes = [field] + [p for p in (os.path.join(SAMPLES, m, "glTF", m + ".gltf")
                                        for m in ("CesiumMan", "Fox", "CesiumMilkTruck"))
                            if os.path.exists(p)]

    print(f"{frames} frames at {args.res}, {args.spp} spp; per frame in ms, median "
          f"[min-max] of {args.repeat} runs; peak MiB at the first / last frame")
    print()
    print("| scene | BVH update | frames/s | pose | BVH | render | builds / refits | "
          "instances placed per frame | peak MiB |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for scene in scenes:
        out_dir = os.path.join(args.work_dir, os.path.splitext(os.path.basename(scene))[0])
        os.makedirs(out_dir, exist_ok=True)
        results = {m: [] for m in MODES}
        for _ in range(args.repeat):
            for mode in MODES:  # In turn, so that drift on a shared machine hits each alike.
                results[mode].append(run(args.glint, scene, out_dir, mode, args))
        for mode in MODES:
            rs = results[mode]
            per_frame = lambda stage: [r["stages"].get(stage, 0.0) / frames for r in rs]  # noqa
            fps = [frames / r["wall"] for r in rs]
            print(f"| {os.path.basename(scene)} | {mode} | {median_text(fps, digits=2)} | "
                  f"{median_text(per_frame('pose'), 1e3)} | {median_text(per_frame('bvh'), 1e3)} "
                  f"| {median_text(per_frame('render'), 1e3)} | {rs[0]['builds']} / "
                  f"{rs[0]['refits']} | {rs[0]['placed']} | {rs[0]['peaks'][0]} / "
                  f"{rs[0]['peaks'][-1]} |")


if __name__ == "__main__":
    main()
