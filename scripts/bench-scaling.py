#!/usr/bin/env python3
"""Ray cost against triangle count: generates terrains (make-bench-terrain.py) of growing size,
runs `glint bench --json` on each with 1 and 2 threads, and prints a Markdown table.

usage: bench-scaling.py GLINT_BINARY WORK_DIR [--res WxH] [--repeat R] [--sizes 1e3,1e4,...]
"""

import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("glint")
    parser.add_argument("work_dir")
    parser.add_argument("--res", default="256x256")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--sizes", default="1e3,1e4,1e5,1e6,2e6")
    parser.add_argument("--threads", default="1,2")
    args = parser.parse_args()
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    threads = [int(t) for t in args.threads.split(",")]
    os.makedirs(args.work_dir, exist_ok=True)

    print(f"| triangles | threads | build ms (glint / embree) | B/tri | primary Mrays/s (glint / "
          f"embree) | diffuse Mrays/s (glint / embree) | shadow Mrays/s (glint / embree) | "
          f"ns per diffuse ray per thread / log2(n) |")
    print("|---:|---:|---|---:|---|---|---|---:|")
    for n in sizes:
        scene = os.path.join(args.work_dir, f"terrain_{n}.gltf")
        if not os.path.exists(scene):
            subprocess.run([sys.executable, os.path.join(HERE, "make-bench-terrain.py"), str(n),
                            scene], check=True, stdout=subprocess.DEVNULL)
        for t in threads:
            out = subprocess.run([args.glint, "bench", scene, "--res", args.res, "--threads",
                                  str(t), "--repeat", str(args.repeat), "--json"], check=True,
                                 capture_output=True, text=True).stdout
            r = json.loads(out)
            g, e = r["glint"], r["embree"] or {}

            def pair(key, fmt="{:.2f}"):
                return fmt.format(g[key]) + (" / " + fmt.format(e[key]) if e else "")

            # Per thread: t threads share the aggregate throughput.
            per_log = 1e3 * t / g["diffuse_mrays"] / math.log2(r["triangles"])
            print(f"| {r['triangles']} | {t} | {pair('build_ms', '{:.1f}')} | "
                  f"{g['bytes_per_triangle']:.1f} | {pair('primary_mrays')} | "
                  f"{pair('diffuse_mrays')} | {pair('shadow_mrays')} | {per_log:.1f} |",
                  flush=True)


if __name__ == "__main__":
    main()
