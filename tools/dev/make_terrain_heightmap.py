#!/usr/bin/env python3
"""Writes scenarios/terrain/bumps.png: the bumpy heightfield of scenarios/bumpy_ground.yaml.

A 161 x 161 grey 16-bit PNG (the scenario spreads it over 20 m x 20 m: 0.125 m a pixel)
whose level is height: a field of round bumps, each h = (1 - cos(2 pi x / L)) (1 - cos(2 pi
y / L)) / 4 on L = 1.6 m cells, with every other row of cells shifted by half a cell, and a
level 4 m disc around the origin where the robot starts. Deterministic: written from the
formula alone, with the standard library (zlib for PNG's deflate).
"""
import math
import struct
import sys
import zlib
from pathlib import Path

SIDE = 161        # pixels a side
EXTENT = 20.0     # metres the scenario spreads them over
CELL = 1.6        # bump spacing [m]
FLAT_RADIUS = 2.0 # level ground around the start [m]


def level(x, y):
    """Height at (x, y) as a fraction of max_height, in [0, 1]."""
    row = math.floor(y / CELL)
    shift = 0.5 * CELL if row % 2 else 0.0
    bump = (1 - math.cos(2 * math.pi * (x + shift) / CELL)) * (1 - math.cos(2 * math.pi * y / CELL)) / 4
    r = math.hypot(x, y)
    fade = min(1.0, max(0.0, (r - FLAT_RADIUS) / 1.0))  # rises over 1 m outside the disc
    return bump * fade


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else (
        Path(__file__).resolve().parent.parent.parent / "scenarios" / "terrain" / "bumps.png")
    rows = []
    for image_row in range(SIDE):  # the image's top row is north (largest y)
        y = EXTENT / 2 - image_row * EXTENT / (SIDE - 1)
        line = b"\x00"  # filter: none
        for column in range(SIDE):
            x = -EXTENT / 2 + column * EXTENT / (SIDE - 1)
            line += struct.pack(">H", round(65535 * level(x, y)))
        rows.append(line)
    header = struct.pack(">IIBBBBB", SIDE, SIDE, 16, 0, 0, 0, 0)  # 16-bit grey
    png = (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header) +
           png_chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + png_chunk(b"IEND", b""))
    out.write_bytes(png)


if __name__ == "__main__":
    main()
