#!/usr/bin/env python3
"""Writes an open hemisphere of radius R (mm) as OBJ: a centre vertex at the pole and rings of 6k
vertices down to the equator, 6 * rings^2 triangles, edges of nearly even length. Its exact
boundary distance is R (pi/2 - theta), theta the polar angle, the reference for the BDM's error.

  python3 tests/bench/hemisphere_obj.py RINGS OUT.obj [R]
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "corpus"))
from make_corpus import ring_triangles  # noqa: E402  (the same disk's triangles)


def main():
    rings = int(sys.argv[1])
    out = sys.argv[2]
    radius = float(sys.argv[3]) if len(sys.argv) > 3 else 100.0
    pts = [(0.0, 0.0, radius)]
    for k in range(1, rings + 1):
        theta = 0.5 * math.pi * k / rings
        for i in range(6 * k):
            phi = 2 * math.pi * i / (6 * k)
            pts.append((radius * math.sin(theta) * math.cos(phi),
                        radius * math.sin(theta) * math.sin(phi), radius * math.cos(theta)))
    tris = ring_triangles(rings)
    with open(out, "w") as f:
        f.write("# open hemisphere, R = %g mm, %d rings, %d triangles\n" % (radius, rings, len(tris)))
        f.write("".join("v %.9g %.9g %.9g\n" % p for p in pts))
        f.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris))


if __name__ == "__main__":
    main()
