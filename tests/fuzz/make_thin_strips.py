#!/usr/bin/env python3
"""Writes thin polygons at the coordinates' precision for a mesher stress run.

Strips (two parallel edges), needles and needle triangles with a flat vertex, 16-256 ulps high,
offset to 1, 1024, 16384, 32768 or 2^22, each with a size a = length / (3 ... 300).
Usage: make_thin_strips.py SEED COUNT OUTDIR  ->  OUTDIR/<name>.poly.txt and, on stdout, one
"<name> <a>" line per polygon. docs/robustness.md ("Known failures", 0) gives the figures of
seeds 1 (200), 2 (300) and 3 (300), meshed with `quadra mesh NAME.poly.txt -a A -o NAME.msh`.
"""
import math
import os
import random
import sys


def thin_polygon(rng):
    o = rng.choice([32768.0, 16384.0, 4194304.0, 1.0, 1024.0])
    u = math.ulp(o)
    h = rng.choice([16, 24, 32, 48, 64, 96, 128, 256]) * u
    length = rng.uniform(2e4, 2e6) * u
    kind = rng.choice(["strip", "needle", "tri"])
    if kind == "strip":
        s1, s2 = rng.uniform(0.001, 0.2) * length, rng.uniform(0.001, 0.2) * length
        pts = [(o, o), (o - length, o), (o - length - s1, o - h), (o + s2, o - h)]
    elif kind == "needle":
        pts = [(o, o), (o - length, o - h),
               (o + rng.uniform(0, 0.3) * length, o - h * rng.uniform(1.5, 3))]
    else:
        pts = [(o + rng.uniform(0.5, 1.5) * length, o - h), (o, o), (o - h, o - 2 * h),
               (o - h, o - h), (o - h, o + rng.uniform(0.5, 1.5) * length)]
    return pts, length / rng.choice([3, 10, 30, 100, 300])


def main():
    seed, count, outdir = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    rng = random.Random(seed)
    os.makedirs(outdir, exist_ok=True)
    for k in range(count):
        pts, a = thin_polygon(rng)
        name = f"s{seed}_{k}"
        with open(os.path.join(outdir, name + ".poly.txt"), "w") as f:
            f.writelines(f"{x!r} {y!r}\n" for x, y in pts)
        print(name, repr(a))


if __name__ == "__main__":
    main()
