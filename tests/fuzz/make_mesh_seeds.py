#!/usr/bin/python3
"""Writes the mesh fuzzer's seeds (layout in tests/fuzz/mesh_fuzzer.cpp). Run in tests/fuzz/corpus/mesh/."""
import struct


def seed(name, divisor, flags, scale, offset, rings):
    b = bytes([divisor, flags | (len(rings) - 1), scale, offset])
    for r in rings:
        b += bytes([len(r) - 3])
        for x, y in r:
            b += struct.pack("<hh", x, y)
    open(name, "wb").write(b)


sq = [(0, 0), (100, 0), (100, 100), (0, 100)]
seed("square", 9, 0, 32, 0, [sq])
seed("lshape", 19, 0, 32, 0, [[(0, 0), (100, 0), (100, 50), (50, 50), (50, 100), (0, 100)]])
seed("square_hole", 11, 0, 32, 0, [sq, [(40, 40), (40, 60), (60, 60), (60, 40)]])
seed("two_holes", 15, 0, 32, 0,
     [sq, [(10, 10), (10, 40), (40, 40), (40, 10)], [(60, 60), (60, 90), (90, 90)]])
seed("collinear", 7, 0, 32, 0,
     [[(0, 0), (25, 0), (50, 0), (75, 0), (100, 0), (100, 50), (100, 100), (50, 100), (0, 100)]])
seed("needle", 5, 0, 32, 0, [[(0, 0), (30000, 1), (30000, 2)]])
seed("comb", 23, 0, 32, 0,
     [[(0, 0), (90, 0), (90, 90), (80, 90), (80, 10), (70, 10), (70, 90), (60, 90), (60, 10),
       (50, 10), (50, 90), (0, 90)]])
seed("offset_1e9", 9, 0, 32, 128 + 30, [sq])
seed("scaled_1e-9", 9, 0, 2, 0, [sq])
seed("no_smooth", 13, 4, 32, 0, [[(0, 0), (100, 0), (60, 40), (100, 100), (0, 100)]])
seed("slit", 17, 0, 32, 0, [[(0, 0), (100, 0), (100, 100), (51, 100), (50, 1), (49, 100), (0, 100)]])
# Dense rings (graded boundary layers, mesh/boundary_layers.cpp): a 60-vertex circle of radius 15
# as a hole at a = 10 (spacing 0.16 a), and a 64-vertex wobbly circle as the outer ring at a = 40.
import math
circle = [(int(50 + 15 * math.cos(-2 * math.pi * i / 60)), int(50 + 15 * math.sin(-2 * math.pi * i / 60)))
          for i in range(60)]
seed("dense_hole", 9, 1, 32, 0, [sq, circle])
blob = [(int(100 * math.cos(2 * math.pi * i / 64) * (1 + 0.1 * math.sin(6 * math.pi * i / 64))),
         int(100 * math.sin(2 * math.pi * i / 64) * (1 + 0.1 * math.sin(6 * math.pi * i / 64))))
        for i in range(64)]
seed("dense_outer", 4, 0, 32, 0, [blob])
