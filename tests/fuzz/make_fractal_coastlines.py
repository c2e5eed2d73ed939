#!/usr/bin/env python3
"""Writes fractal coastlines with lakes as holes, boundaries denser than the element size.

Midpoint displacement: 16 vertices on a circle, every edge split at its midpoint moved across
it by up to 0.25 of its length (shrinking by 0.8 per level) until the ring has VERTICES
vertices; SEED % 4 lakes of the same kind (radius 0.04-0.1, VERTICES / 16 but at least 64
vertices, counter-clockwise like the coast: the readers orient holes), placed apart.
Usage: make_fractal_coastlines.py SEED VERTICES OUT.poly.txt  ->  OUT.poly.txt and, on stdout,
"<a for 1e3> <a for 1e4> <a for 1e5>" (a = sqrt(area / N)). docs/robustness.md ("Campaign of
2026-12-22 (third session)") gives the figures of seeds 11-18 at 1 024, 4 096 and 16 384
vertices, meshed with `quadra mesh OUT.poly.txt -a A -o OUT.msh`.
"""
import math
import random
import sys


def fractal_ring(rng, cx, cy, r, vertices, amp):
    pts = [(cx + r * math.cos(2 * math.pi * i / 16), cy + r * math.sin(2 * math.pi * i / 16))
           for i in range(16)]
    while len(pts) < vertices:
        out = []
        for i, a in enumerate(pts):
            b = pts[(i + 1) % len(pts)]
            dx, dy = b[0] - a[0], b[1] - a[1]
            d = rng.uniform(-amp, amp)
            out += [a, ((a[0] + b[0]) / 2 - dy * d, (a[1] + b[1]) / 2 + dx * d)]
        pts, amp = out, amp * 0.8
    return pts


def area(ring):
    n = len(ring)
    return abs(sum(ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1]
                   for i in range(n))) / 2


def main():
    seed, vertices, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    rng = random.Random(seed)
    rings = [fractal_ring(rng, 0.0, 0.0, 1.0, vertices, 0.25)]
    placed = []
    for _ in range(seed % 4):
        for _ in range(100):
            cx, cy, r = rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(0.04, 0.1)
            if all(math.hypot(cx - x, cy - y) > r + q + 0.08 for x, y, q in placed):
                break
        placed.append((cx, cy, r))
        rings.append(fractal_ring(rng, cx, cy, r, max(64, vertices // 16), 0.15))
    with open(out, "w") as f:
        for i, ring in enumerate(rings):
            if i:
                f.write("hole\n")
            f.writelines(f"{x!r} {y!r}\n" for x, y in ring)
    domain = area(rings[0]) - sum(area(h) for h in rings[1:])
    print(" ".join(repr(math.sqrt(domain / n)) for n in (1e3, 1e4, 1e5)))


if __name__ == "__main__":
    main()
