#!/usr/bin/env python3
"""Writes a heavy test robot, as a published robot with a CAD-export base mesh looks: the
paper robot with its chassis shell drawn from a finely tessellated binary STL.

  python3 tools/dev/make_heavy_robot.py OUT_DIR [--vertices N]

OUT_DIR/meshes/heavy_chassis.stl: a rounded box (superellipsoid |x/a|^6 + |y/b|^6 + |z/c|^6 = 1,
0.70 x 0.44 x 0.20 m like the paper robot's shell) with about N vertices (100,000 by
default: 200,000 triangles, 10 MB, so it is written where it is needed, not committed).
OUT_DIR/heavy_wmr.urdf: robots/paper_wmr/paper_wmr.urdf with that chassis visual, its other
meshes copied into OUT_DIR/meshes/ (a robot's meshes live in its folder), its collision
shapes and inertias as they are, so a run's physics is the paper robot's and only its
frames differ.
"""

import argparse
import math
import os
import shutil
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HALF_SIZE = (0.35, 0.22, 0.10)  # [m]
EXPONENT = 6.0  # of the superellipsoid: 2 an ellipsoid, larger a box with rounder edges


def signed_power(value, power):
    return math.copysign(abs(value) ** power, value)


def chassis_triangles(vertices):
    """The superellipsoid's triangles [(a, b, c)] in metres, counter-clockwise from outside,
    on a latitude-longitude grid of about `vertices` vertices (two poles, rings between)."""
    rings = max(3, int(round(math.sqrt(vertices / 2.0))))
    around = max(3, (vertices - 2) // rings)
    e = 2.0 / EXPONENT
    grid = []
    for i in range(rings):
        lat = -math.pi / 2 + math.pi * (i + 1) / (rings + 1)
        cl, sl = signed_power(math.cos(lat), e), signed_power(math.sin(lat), e)
        row = []
        for j in range(around):
            lon = -math.pi + 2 * math.pi * j / around
            row.append((HALF_SIZE[0] * cl * signed_power(math.cos(lon), e),
                        HALF_SIZE[1] * cl * signed_power(math.sin(lon), e), HALF_SIZE[2] * sl))
        grid.append(row)
    south, north = (0.0, 0.0, -HALF_SIZE[2]), (0.0, 0.0, HALF_SIZE[2])
    tris = []
    for j in range(around):
        k = (j + 1) % around
        tris.append((south, grid[0][k], grid[0][j]))
        tris.append((north, grid[-1][j], grid[-1][k]))
        for i in range(rings - 1):
            a, b, c, d = grid[i][j], grid[i][k], grid[i + 1][k], grid[i + 1][j]
            tris.append((a, b, c))
            tris.append((a, c, d))
    return tris, rings * around + 2


def facet_normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def write_binary_stl(path, triangles):
    facet = struct.Struct("<12fH")
    with open(path, "wb") as f:
        f.write(b"wmrsim heavy test chassis".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        f.write(b"".join(facet.pack(*facet_normal(a, b, c), *a, *b, *c, 0) for a, b, c in triangles))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--vertices", type=int, default=100000)
    args = parser.parse_args()
    meshes = os.path.join(args.out_dir, "meshes")
    os.makedirs(meshes, exist_ok=True)
    triangles, vertex_count = chassis_triangles(args.vertices)
    write_binary_stl(os.path.join(meshes, "heavy_chassis.stl"), triangles)
    paper = os.path.join(ROOT, "robots", "paper_wmr")
    for name in os.listdir(os.path.join(paper, "meshes")):
        if name != "chassis_shell.obj":
            shutil.copy(os.path.join(paper, "meshes", name), meshes)
    with open(os.path.join(paper, "paper_wmr.urdf")) as f:
        urdf = f.read()
    urdf = urdf.replace('filename="meshes/chassis_shell.obj"', 'filename="meshes/heavy_chassis.stl"')
    urdf = urdf.replace('<robot name="paper_wmr">', '<robot name="heavy_wmr">')
    with open(os.path.join(args.out_dir, "heavy_wmr.urdf"), "w") as f:
        f.write(urdf)
    print(f"{args.out_dir}: meshes/heavy_chassis.stl ({vertex_count} vertices, {len(triangles)} triangles), heavy_wmr.urdf")


if __name__ == "__main__":
    main()
