#!/usr/bin/env python3
"""Prints tools/dev/validate's side-by-side table: per case, how far wmrsim's trajectory,
the planar Coulomb model's and MuJoCo's replays of it lie apart, their peak lateral
velocities and, for a skid steer, their turn ratios chi against the closed form.

Usage: validation_table.py CASE_DIR...
Each CASE_DIR holds log.csv (wmrsim, per physics step) and, where they were made,
planar.csv and mujoco.csv (t,x,y,theta,v,v_lat,w of the same axle-centre point at the
same times), mujoco_replay.err (its stderr: the wheel-speed tracking line) and, for a skid
steer, skid_steer.txt ("name value" lines: wheel_radius r, track B, wheelbase L [m]) and
fixed.txt (mujoco_replay --fixed's "name value" lines, chi among them). A missing or
unreadable file gives "n/a", never an error: the table reports what there is.
"""

import csv
import math
import os
import re
import sys

SOURCES = ("wmrsim", "planar", "mujoco")
FILES = {"wmrsim": "log.csv", "planar": "planar.csv", "mujoco": "mujoco.csv"}
PAIRS = (("wmrsim", "planar"), ("wmrsim", "mujoco"), ("planar", "mujoco"))


def read_columns(path, names):
    """The named columns of a CSV file as float lists, or None if it cannot be read."""
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            index = [header.index(n) for n in names]
            columns = [[] for _ in names]
            for row in reader:
                if not row:
                    continue
                for column, i in zip(columns, index):
                    column.append(float(row[i]))
            return dict(zip(names, columns)) if columns[0] else None
    except (OSError, StopIteration, ValueError, IndexError):
        return None


def unwrap(angles):
    """A heading series made continuous: wmrsim logs theta wrapped to (-pi, pi]; rows a
    physics step apart turn by far less than pi, so the unwrapping is exact."""
    out, offset = [], 0.0
    for k, a in enumerate(angles):
        if k > 0:
            offset += math.remainder(a - angles[k - 1], 2.0 * math.pi) - (a - angles[k - 1])
        out.append(a + offset)
    return out


def read_values(path):
    values = {}
    try:
        with open(path) as f:
            for line in f:
                parts = line.split()
                if len(parts) == 2:
                    values[parts[0]] = float(parts[1])
    except (OSError, ValueError):
        return {}
    return values


def distances(a, b):
    """RMS and final planar distance [m], final heading gap [rad] over the common rows."""
    n = min(len(a["t"]), len(b["t"]))
    if n == 0 or any(abs(a["t"][k] - b["t"][k]) > 1e-6 for k in (0, n - 1)):
        return None
    squares = 0.0
    for k in range(n):
        squares += (a["x"][k] - b["x"][k]) ** 2 + (a["y"][k] - b["y"][k]) ** 2
    final = math.hypot(a["x"][n - 1] - b["x"][n - 1], a["y"][n - 1] - b["y"][n - 1])
    heading = abs(a["theta"][n - 1] - b["theta"][n - 1])
    return math.sqrt(squares / n), final, heading, n


def steady_chi(trajectory, log, radius, track):
    """chi = r mean(w_r - w_l) / (B mean(w)) over the second half of the run."""
    n = min(len(trajectory["w"]), len(log["wheel_w_l"]))
    start = n // 2
    if n - start < 1:
        return None
    w = sum(trajectory["w"][start:n]) / (n - start)
    difference = sum(log["wheel_w_r"][k] - log["wheel_w_l"][k] for k in range(start, n)) / (n - start)
    if abs(w) < 1e-9:
        return math.inf
    return radius * difference / (track * w)


def number(value, digits=4):
    if value is None:
        return "n/a"
    if isinstance(value, str):
        return value
    if math.isinf(value):
        return "inf"
    return f"{value:.{digits}g}"


def tracking_note(path):
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return None
    found = re.search(r"off the log's by at most (\S+) rad/s \((\S+) %", text)
    return f"{float(found.group(1)):.2g} ({float(found.group(2)):.2g}%)" if found else None


def main(argv):
    cases = argv[1:]
    if not cases:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    base = ("t", "x", "y", "theta", "v", "v_lat", "w")
    table = []  # rows of (label, per-case cell)

    def row(label, cells):
        table.append((label, cells))

    data = []
    for case in cases:
        sources = {}
        for s in SOURCES:
            names = base + (("wheel_w_l", "wheel_w_r") if s == "wmrsim" else ())
            sources[s] = read_columns(os.path.join(case, FILES[s]), names)
            if sources[s]:
                sources[s]["theta"] = unwrap(sources[s]["theta"])
        skid = read_values(os.path.join(case, "skid_steer.txt"))
        if skid:
            skid["mujoco_spin_chi"] = read_values(os.path.join(case, "fixed.txt")).get("chi")
        data.append((case, sources, skid))

    for label, index, unit in (("RMS distance", 0, "m"), ("final distance", 1, "m"),
                               ("final heading gap", 2, "rad")):
        for a, b in PAIRS:
            cells = []
            for _, sources, _ in data:
                d = distances(sources[a], sources[b]) if sources[a] and sources[b] else None
                cells.append(number(d[index]) if d else "n/a")
            row(f"{label} [{unit}] {a}-{b}", cells)
    for s in SOURCES:
        cells = []
        for _, sources, _ in data:
            t = sources[s]
            cells.append(number(max(abs(v) for v in t["v_lat"])) if t else "n/a")
        row(f"peak |v_lat| [m/s] {s}", cells)
    # The mean is the steady skid's figure; a peak also counts contact chatter.
    for s in SOURCES:
        cells = []
        for _, sources, _ in data:
            t = sources[s]
            half = [abs(v) for v in t["v_lat"][len(t["v_lat"]) // 2:]] if t else []
            cells.append(number(sum(half) / len(half)) if half else "n/a")
        row(f"mean |v_lat|, last half [m/s] {s}", cells)
    for s in SOURCES:
        cells = []
        for _, sources, _ in data:
            t = sources[s]
            cells.append(number(t["theta"][-1]) if t else "n/a")
        row(f"final heading [rad] {s}", cells)
    row("mujoco drive-speed error max [rad/s]",
        [number(tracking_note(os.path.join(case, "mujoco_replay.err"))) for case, _, _ in data])

    if any(skid for _, _, skid in data):
        for s in SOURCES:
            cells = []
            for _, sources, skid in data:
                if not skid or not sources[s] or not sources["wmrsim"]:
                    cells.append("-" if not skid else "n/a")
                    continue
                cells.append(number(steady_chi(sources[s], sources["wmrsim"],
                                               skid["wheel_radius"], skid["track"])))
            row(f"chi, last half [-] {s}", cells)
        row("chi [-] mujoco --fixed spin",
            [number(skid.get("mujoco_spin_chi")) if skid else "-" for _, _, skid in data])
        row("chi [-] closed form 1 + (L/B)^2",
            [number(1.0 + (skid["wheelbase"] / skid["track"]) ** 2) if skid else "-"
             for _, _, skid in data])

    names = [os.path.basename(os.path.normpath(case)) for case in cases]
    label_width = max(len(label) for label, _ in table)
    widths = [max(len(n), max(len(cells[i]) for _, cells in table)) for i, n in enumerate(names)]
    print(" " * label_width + "  " + "  ".join(n.rjust(w) for n, w in zip(names, widths)))
    for label, cells in table:
        print(label.ljust(label_width) + "  " + "  ".join(c.rjust(w) for c, w in zip(cells, widths)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
