#!/usr/bin/env python3
"""Writes scenarios/paths/circle_10hz.csv: the paper's circle, sampled.

The circle of scenarios/paper_circle.yaml (speed 1 m/s, turn rate 1 rad/s, starting at
the origin heading along +x, so centred at (0, 1) with radius 1 m):
    x = sin t,  y = 1 - cos t,  theta = t (wrapped to (-pi, pi]),
sampled every 0.1 s (10 Hz) from t = 0 to 20 s, the duration of the scenarios that
read it. Values are written as Python's repr, the shortest text that reads back as
the same double. Re-run after a change:  python3 tools/dev/make_circle_csv.py
"""

import math
import os

RATE_HZ = 10
DURATION_S = 20.0
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenarios", "paths",
                   "circle_10hz.csv")


def wrapped(angle):
    """The angle in (-pi, pi]."""
    a = math.remainder(angle, 2.0 * math.pi)
    return a + 2.0 * math.pi if a <= -math.pi else a


def main():
    rows = ["# The unit circle at 1 m/s, 1 rad/s, sampled at 10 Hz (tools/dev/make_circle_csv.py).",
            "t,x,y,theta"]
    for i in range(int(DURATION_S * RATE_HZ) + 1):
        t = i / RATE_HZ
        rows.append(",".join(repr(v) for v in (t, math.sin(t), 1.0 - math.cos(t), wrapped(t))))
    with open(OUT, "w", encoding="ascii") as out:
        out.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
