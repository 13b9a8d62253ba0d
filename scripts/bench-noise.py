#!/usr/bin/env python3
"""How fast glass converges next to an opaque scene (issue 17): RMS error per spp against a
high-spp render of glint itself.

A benchmark, never run in CI; it needs only glint and OpenImageIO's `idiff`. For each scene and
each binary it renders a reference at --ref-spp, then the same at every --spp with another
seed, and prints the RMS error over R, G, B against that binary's own reference (scene-linear
EXR, `idiff -a`). An unbiased estimator's error falls like 1 / sqrt(spp): 2x per 4x samples.
The default environment is uniform white: a sky's sun, seen in mirror-like glass, puts values
in the thousands into a few pixels, whose noise would be all the RMS error measured.

    scripts/bench-noise.py [--glint build/glint,/tmp/glint-before] [--spp 16,64,256]
        [--ref-spp 1024] [--res 256x144] [--env 1,1,1] [--out /tmp/noise] [--keep] SCENE...
"""

import argparse
import re
import subprocess
import sys
from pathlib import Path


def render(glint, scene, out, spp, seed, args):
    if args.keep and out.exists():
        return
    subprocess.run([glint, "render", str(scene), "-o", str(out), "--spp", str(spp), "--seed",
                    str(seed), "--res", args.res, "--env", args.env, "--max-depth",
                    str(args.max_depth), "--quiet"], check=True, stderr=subprocess.DEVNULL)


def rgb(path):
    """The image's R, G, B alone: glint's EXR also holds depth, normal and other AOV channels."""
    out = path.with_suffix(".rgb.exr")
    subprocess.run(["oiiotool", str(path), "--ch", "R,G,B", "-o", str(out)], check=True)
    return out


def rms(a, b):
    out = subprocess.run(["idiff", "-a", str(rgb(a)), str(rgb(b))], capture_output=True,
                         text=True).stdout
    match = re.search(r"RMS error = ([0-9.eE+-]+)", out)
    if not match:
        sys.exit(f"bench-noise: no RMS error in idiff's output:\n{out}")
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="+", type=Path)
    parser.add_argument("--glint", default="build/glint")
    parser.add_argument("--spp", default="16,64,256")
    parser.add_argument("--ref-spp", type=int, default=1024)
    parser.add_argument("--res", default="256x144")
    parser.add_argument("--env", default="1,1,1")
    parser.add_argument("--max-depth", type=int, default=16)
    parser.add_argument("--out", type=Path, default=Path("/tmp/noise"))
    parser.add_argument("--keep", action="store_true",
                        help="Keep renders already in --out (after an interrupted run)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    binaries = args.glint.split(",")
    spps = [int(s) for s in args.spp.split(",")]
    print(f"| scene | glint | " + " | ".join(f"RMS at {s} spp" for s in spps) +
          " | ratio per 4x spp |")
    print("|---|---|" + "---|" * (len(spps) + 1))
    for scene in args.scenes:
        for b, glint in enumerate(binaries):
            reference = args.out / f"{scene.stem}.{b}.ref.exr"
            render(glint, scene, reference, args.ref_spp, 1, args)
            errors = []
            for spp in spps:
                image = args.out / f"{scene.stem}.{b}.{spp}.exr"
                render(glint, scene, image, spp, 2, args)
                errors.append(rms(image, reference))
            ratios = [errors[i] / errors[i + 1] for i in range(len(errors) - 1)]
            print(f"| {scene.stem} | {glint} | " + " | ".join(f"{e:.5f}" for e in errors) +
                  " | " + ", ".join(f"{r:.2f}" for r in ratios) + " |", flush=True)


if __name__ == "__main__":
    main()
