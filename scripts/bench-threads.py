#!/usr/bin/env python3
"""Thread scaling of whole renders (issue 20, goal 3): the render stage at 1 thread and at N.

A benchmark, never run in CI; it needs only glint. For each scene it runs rounds of two
renders, `glint render SCENE --threads 1` then `--threads N` (same --res, --spp and seed), and
reads the render stage's wall-clock time from `--timings`, which leaves out loading, the BVH
build and writing, as the peers' timings in bench-cbox.py do. It prints, per scene, both
medians with their ranges, the scaling of the medians, the median of the rounds' own ratios,
and the ratio of the fastest runs. On a shared host a neighbour can slow any run, and a run
that needs both cores more often than one that needs one; the fastest runs are the least
disturbed, and the spread says how much to trust the medians.

    scripts/bench-threads.py [--glint build/glint] [--threads 2] [--rounds 5] [--res 256x256]
        [--spp 16] SCENE...
"""

import argparse
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def render_seconds(glint, scene, threads, args, out):
    """The render stage of one render, in seconds."""
    result = subprocess.run(
        [glint, "render", str(scene), "-o", str(out), "--res", args.res, "--spp", str(args.spp),
         "--threads", str(threads), "--timings", "--quiet"],
        capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"bench-threads: {scene}: glint failed: {result.stderr.strip()}")
    match = re.search(r"render ([0-9.]+) s", result.stdout + result.stderr)
    if not match:
        sys.exit(f"bench-threads: {scene}: no render stage in glint's --timings line")
    return float(match.group(1))


def spread(times):
    return f"{statistics.median(times):.2f} ({min(times):.2f}-{max(times):.2f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="+", type=Path)
    parser.add_argument("--glint", default=str(HERE.parent / "build" / "glint"))
    parser.add_argument("--threads", type=int, default=2, help="the many-thread count (default 2)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--res", default="256x256")
    parser.add_argument("--spp", type=int, default=16)
    args = parser.parse_args()
    if args.threads < 2 or args.rounds < 1:
        sys.exit("bench-threads: --threads must be 2 or more and --rounds 1 or more")

    n = args.threads
    print(f"# render stage, {args.res}, {args.spp} spp, {args.rounds} rounds of 1 then {n} "
          f"threads\n")
    print(f"| scene | 1 thread, s | {n} threads, s | scaling of medians | median of rounds | "
          f"fastest runs |")
    print("|---|---|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory(prefix="bench-threads-") as work:
        out = Path(work) / "frame.exr"
        for scene in args.scenes:
            one, many = [], []
            for _ in range(args.rounds):
                one.append(render_seconds(args.glint, scene, 1, args, out))
                many.append(render_seconds(args.glint, scene, n, args, out))
            rounds = [a / b for a, b in zip(one, many)]
            print(f"| {scene.stem} | {spread(one)} | {spread(many)} | "
                  f"{statistics.median(one) / statistics.median(many):.2f} | "
                  f"{statistics.median(rounds):.2f} | {min(one) / min(many):.2f} |", flush=True)


if __name__ == "__main__":
    main()
