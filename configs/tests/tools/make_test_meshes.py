#!/usr/bin/env python3
"""Generates the meshes of the test-set studies (configs/tests/*.yaml): square
tiles with a round hole, binary STL, millimetres.

Pure Python 3 standard library; the mesh helpers (Mesh, check_closed) are the
shipped scenes' own, from configs/scenes/tools/make_meshes.py. Run from anywhere:

    python3 configs/tests/tools/make_test_meshes.py            # writes configs/tests/meshes/*.stl
    python3 configs/tests/tools/make_test_meshes.py --check    # only verifies the committed files match

A tile is an extruded annulus-in-a-square: a plate of side D + 2 * WEB and
thickness 20 with a round hole of diameter D through its middle. Frame: the
plate's centre at the origin, its faces at z = -10 and z = +10, the hole's axis
along z. A study places the tile with a pose (rpy [0, 90, 0] turns the hole's
axis onto world x for a vertical panel) and closes the rest of the panel with
boxes that overlap the tile's outer band by 1 mm.

The hole is a regular polygon of N = 64 sides (32 for holes under 30 mm)
circumscribed about the circle of diameter D: its flats are at D / 2 from the
axis, its corners at D / 2 / cos(pi / N), so the hole is nowhere narrower than
D. N is a multiple of 8, so the rays from the axis through the polygon's
corners hit the square's corners too: each polygon corner is joined to the
point where its ray meets the square, and the face between circle and square
is a strip of quads (no T-junctions). Every mesh is closed and outward
oriented; the script checks that every edge has exactly one opposite partner
and the volume is positive before writing. Same script, same bytes.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
MESH_DIR = os.path.normpath(os.path.join(HERE, "..", "meshes"))
sys.path.insert(0, os.path.join(ROOT, "configs", "scenes", "tools"))
from make_meshes import Mesh, check_closed, stl_bytes, write_or_check  # noqa: E402  (the shipped scenes' helpers)

THICKNESS = 20.0
WEB = 40.0  # tile border around the hole, each side


def round_hole_tile(diameter, web=WEB, thickness=THICKNESS):
    n = 64 if diameter >= 30.0 else 32
    r_corner = diameter / 2.0 / math.cos(math.pi / n)
    half = diameter / 2.0 + web
    mesh = Mesh()
    h = thickness / 2.0
    inner, outer = [], []
    for k in range(n):
        a = 2.0 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        inner.append((r_corner * c, r_corner * s))
        t = half / max(abs(c), abs(s))  # the ray's hit on the square
        x, y = t * c, t * s
        # Snap to the square exactly (the corners at 45 degrees and the side midpoints).
        x = max(-half, min(half, x))
        y = max(-half, min(half, y))
        outer.append((x, y))
    top_in = [mesh.vertex((x, y, h)) for x, y in inner]
    top_out = [mesh.vertex((x, y, h)) for x, y in outer]
    bot_in = [mesh.vertex((x, y, -h)) for x, y in inner]
    bot_out = [mesh.vertex((x, y, -h)) for x, y in outer]
    for k in range(n):
        k1 = (k + 1) % n
        # Top face (normal +z): counter-clockwise seen from +z.
        mesh.add_quad(top_in[k], top_out[k], top_out[k1], top_in[k1])
        # Bottom face (normal -z).
        mesh.add_quad(bot_in[k], bot_in[k1], bot_out[k1], bot_out[k])
        # Outer wall (normal away from the axis).
        mesh.add_quad(bot_out[k], bot_out[k1], top_out[k1], top_out[k])
        # Hole wall (normal toward the axis).
        mesh.add_quad(bot_in[k], top_in[k], top_in[k1], bot_in[k1])
    if mesh.signed_volume() < 0:
        mesh.flip()
    return mesh


# Hole diameters of the studies: the 14 mm hole admits the 10 mm sphere but no finger;
# 60 and 120 are the panel and shelf holes.
MESHES = {f"round_hole_tile_{d}.stl": (lambda d=d: round_hole_tile(float(d))) for d in (14, 60, 120)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=MESH_DIR, help="output folder (default: configs/tests/meshes)")
    parser.add_argument("--check", action="store_true", help="verify the files in --out match, write nothing")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    stale = []
    for name, build in MESHES.items():
        mesh = build()
        check_closed(mesh, name)
        data = stl_bytes(mesh, name, label="test set ", generator="configs/tests/tools/make_test_meshes.py")
        lo, hi = mesh.bounds()
        expected_volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])
        print(f"{name}: {len(mesh.triangles)} triangles, bounds "
              f"[{lo[0]:.1f} {lo[1]:.1f} {lo[2]:.1f}] .. [{hi[0]:.1f} {hi[1]:.1f} {hi[2]:.1f}] mm, "
              f"volume {mesh.signed_volume() / 1e3:.1f} cm3 (solid square {expected_volume / 1e3:.1f} cm3)")
        path = os.path.join(args.out, name)
        write_or_check(path, data, args.check, stale, name)
    if stale:
        print("out of date: " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
