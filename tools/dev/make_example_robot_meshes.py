#!/usr/bin/env python3
"""Writes the example robots' meshes as their vendors would ship them: STL in millimetres
(scaled by 0.001 in the URDF), binary for the chassis, ASCII for the wheels.

  python3 tools/dev/make_example_robot_meshes.py

robots/mini_diff_drive/meshes/: base.stl (a rounded-corner chassis plate with a mast,
binary; also the chassis's collision mesh, a convex hull), wheel.stl (a 33 mm tyre,
ASCII, axle along z as CAD exports it: the URDF turns it onto y).
robots/skid_steer/meshes/: body.stl (a chamfered box, binary), wheel.stl (a 100 mm
tyre, ASCII, axle along z).
"""

import math
import os
import struct
import sys


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def prism(outline, z0, z1):
    """Triangles of a closed prism over a convex counter-clockwise outline [(x, y)]."""
    tris = []
    n = len(outline)
    cx = sum(p[0] for p in outline) / n
    cy = sum(p[1] for p in outline) / n
    for i in range(n):
        a, b = outline[i], outline[(i + 1) % n]
        tris.append(((cx, cy, z1), (a[0], a[1], z1), (b[0], b[1], z1)))
        tris.append(((cx, cy, z0), (b[0], b[1], z0), (a[0], a[1], z0)))
        tris.append(((a[0], a[1], z0), (b[0], b[1], z0), (b[0], b[1], z1)))
        tris.append(((a[0], a[1], z0), (b[0], b[1], z1), (a[0], a[1], z1)))
    return tris


def rounded_rectangle(length, width, radius, segments=6):
    points = []
    corners = [(length / 2 - radius, width / 2 - radius, 0), (-length / 2 + radius, width / 2 - radius, 90),
               (-length / 2 + radius, -width / 2 + radius, 180), (length / 2 - radius, -width / 2 + radius, 270)]
    for cx, cy, start in corners:
        for k in range(segments + 1):
            a = math.radians(start + 90.0 * k / segments)
            points.append((cx + radius * math.cos(a), cy + radius * math.sin(a)))
    return points


def circle(radius, segments):
    return [(radius * math.cos(2 * math.pi * k / segments), radius * math.sin(2 * math.pi * k / segments))
            for k in range(segments)]


def chamfered(length, width, chamfer):
    l, w, c = length / 2, width / 2, chamfer
    return [(l, -w + c), (l, w - c), (l - c, w), (-l + c, w), (-l, w - c), (-l, -w + c), (-l + c, -w), (l - c, -w)]


def write_binary(path, tris):
    with open(path, "wb") as f:
        f.write(b"wmrsim example mesh".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(*t)))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def write_ascii(path, name, tris):
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for t in tris:
            f.write("  facet normal {:.6f} {:.6f} {:.6f}\n    outer loop\n".format(*normal(*t)))
            for p in t:
                f.write("      vertex {:.4f} {:.4f} {:.4f}\n".format(*p))
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "robots")
    mini = os.path.join(root, "mini_diff_drive", "meshes")
    skid = os.path.join(root, "skid_steer", "meshes")
    # Millimetres, z up from the bottom of the plate (the URDF places it).
    base = prism(rounded_rectangle(180.0, 130.0, 30.0), 0.0, 50.0) + prism(circle(30.0, 24), 50.0, 90.0)
    write_binary(os.path.join(mini, "base.stl"), base)
    write_ascii(os.path.join(mini, "wheel.stl"), "mini_wheel", prism(circle(33.0, 32), -9.0, 9.0))
    write_binary(os.path.join(skid, "body.stl"), prism(chamfered(500.0, 300.0, 40.0), -75.0, 75.0))
    write_ascii(os.path.join(skid, "wheel.stl"), "skid_wheel", prism(circle(100.0, 40), -30.0, 30.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
