#!/usr/bin/env python3
"""Writes the sample scene cloud for the selection examples: a table top under the support bracket.

Points every 4 mm on a 0.6 m x 0.6 m table top at world z = 0.02 (the bracket's base rests on it: the request puts
the object frame at (0.5, 0, 0.02)), with 0.5 mm of depth noise, as a stereo camera would see it; the bracket
itself is left out, like a segmented-out object. Deterministic (seeded); the output is committed, this script is
its provenance.
"""
import random
import sys

random.seed(3)
points = []
step = 0.004
for i in range(150):
    for j in range(150):
        x = 0.2 + i * step
        y = -0.3 + j * step
        points.append((x, y, 0.02 + random.gauss(0.0, 0.0005)))

out = open(sys.argv[1] if len(sys.argv) > 1 else "table_scene.pcd", "w")
out.write("# .PCD v0.7 - sample table top for examples/selection (scripts/make_sample_scene.py)\n")
out.write("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
out.write(f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(points)}\nDATA ascii\n")
for p in points:
    out.write(f"{p[0]:.5f} {p[1]:.5f} {p[2]:.5f}\n")
