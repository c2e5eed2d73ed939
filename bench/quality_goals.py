#!/usr/bin/python3
"""The direct mesher's quality goals (issue 3) from Gmsh's figures, as the rows of
tests/mesh/quality_goals_test.cpp.

    bench/quality_goals.py [ANCHOR_CSV] [POLYGON_DIR]

ANCHOR_CSV: gmsh-anchor.csv (default ../shared/data/polygons/gmsh-anchor.csv), Gmsh 4.8.4's two
settings on every polygon at 1e3, 1e4 and 1e5 quads. POLYGON_DIR: the .poly.txt files (default:
the CSV's directory). Per polygon and target (1e4, 1e5): min SJ = the better Gmsh setting's, or
0.9 sin(smallest interior angle) where that angle is under 40 degrees; p01 and mean = the better
setting's; irregular = Blossom's (the setting without subdivision).
"""
import csv
import math
import os
import sys


def rings(path):
    out, cur = [], []
    for raw in open(path):
        line = raw.split("#", 1)[0].strip()
        if not line or line.lower() == "hole":
            if cur:
                out.append(cur)
                cur = []
            continue
        x, y = line.replace(",", " ").split()[:2]
        cur.append((float(x), float(y)))
    if cur:
        out.append(cur)
    return out


def smallest_interior_angle(rs):
    """Degrees; the outer ring's interior is left of a counter-clockwise walk, a hole's right."""
    best = 180.0
    for k, r in enumerate(rs):
        n = len(r)
        area2 = sum(r[i][0] * r[(i + 1) % n][1] - r[(i + 1) % n][0] * r[i][1] for i in range(n))
        inside_left = (area2 > 0) == (k == 0)
        for i in range(n):
            a, b, c = r[i - 1], r[i], r[(i + 1) % n]
            ux, uy, wx, wy = a[0] - b[0], a[1] - b[1], c[0] - b[0], c[1] - b[1]
            if (ux, uy) == (0, 0) or (wx, wy) == (0, 0):
                continue
            turn = math.degrees(math.atan2(ux * wy - uy * wx, ux * wx + uy * wy))
            best = min(best, (-turn) % 360.0 if inside_left else turn % 360.0)
    return best


def main():
    anchor = sys.argv[1] if len(sys.argv) > 1 else "../shared/data/polygons/gmsh-anchor.csv"
    polydir = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(anchor)
    rows = list(csv.DictReader(open(anchor)))
    for name in sorted({r["polygon"] for r in rows}):
        angle = smallest_interior_angle(rings(os.path.join(polydir, name + ".poly.txt")))
        for n in (10000, 100000):
            both = [r for r in rows if r["polygon"] == name and int(r["target_quads"]) == n]
            blossom = [r for r in both if "subdivision" not in r["gmsh_setting"]][0]
            best = lambda key: max(float(r[key]) for r in both)
            sj_min = 0.9 * math.sin(math.radians(angle)) if angle < 40 else best("sj_min")
            print(f'    {{"{name}", {n}, {sj_min:.6f}, {best("sj_p01"):.4f}, '
                  f'{best("sj_mean"):.4f}, {float(blossom["irregular_fraction"]):.4f}}},'
                  f"  // smallest angle {angle:.4f}")


if __name__ == "__main__":
    main()
