#!/usr/bin/python3
"""Heat map of one metric over a two-parameter sweep, from a sweep's results.csv.

    plot_sweep.py RESULTS_CSV --x KEY --y KEY --metric NAME [--out PNG] [--title TEXT] [--log]

e.g. the slip-onset map of scenarios/sweeps/slip_onset.yaml:

    /usr/bin/python3 tools/plots/plot_sweep.py out/slip_onset/results.csv \\
        --x physics.ground_friction --y trajectory.speed --metric rms_position_error_m

Each cell is one (x, y) grid point; with Monte Carlo samples per point it shows their
mean. Cells whose runs did not all end `ok`, `threshold_missed` or `lost_path` (diverged,
error, crashed) are hatched and labelled with their status. The default output is
<folder of RESULTS_CSV>/plots/<metric>.png, written under a temporary name and renamed
into place. Run it with Debian's interpreter (/usr/bin/python3) and python3-matplotlib.
Exit status: 0 done, 2 bad input (missing file, column or non-numeric value).
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_csv import GOOD_STATUSES, load_rows, save_figure  # noqa: E402
import sweep_csv  # noqa: E402

TOOL = "plot_sweep.py"

def as_number(text, what):
    return sweep_csv.as_number(TOOL, text, what)


def load(path, x_key, y_key, metric):
    rows = load_rows(TOOL, path, (x_key, y_key, metric))
    cells = {}
    for row in rows:
        x = as_number(row[x_key], f"{path}: run {row['index']}: {x_key}")
        y = as_number(row[y_key], f"{path}: run {row['index']}: {y_key}")
        cell = cells.setdefault((x, y), {"values": [], "bad": set()})
        if row["status"] not in GOOD_STATUSES:
            cell["bad"].add(row["status"])
        if row[metric] != "":
            value = as_number(row[metric], f"{path}: run {row['index']}: {metric}")
            if math.isfinite(value):
                cell["values"].append(value)
    return cells


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="results.csv of a sweep (or of a merge)")
    parser.add_argument("--x", required=True, help="parameter on the horizontal axis")
    parser.add_argument("--y", required=True, help="parameter on the vertical axis")
    parser.add_argument("--metric", required=True, help="metric column to colour by")
    parser.add_argument("--out", help="PNG to write (default: <folder>/plots/<metric>.png)")
    parser.add_argument("--title", help="title (default: the metric over the two keys)")
    parser.add_argument("--log", action="store_true",
                        help="logarithmic colour scale (for metrics spanning decades)")
    args = parser.parse_args()

    cells = load(args.results, args.x, args.y, args.metric)
    xs = sorted({x for x, _ in cells})
    ys = sorted({y for _, y in cells})
    grid = [[math.nan] * len(xs) for _ in ys]
    for (x, y), cell in cells.items():
        if cell["values"]:
            grid[ys.index(y)][xs.index(x)] = sum(cell["values"]) / len(cell["values"])

    fig, ax = plt.subplots(figsize=(8.0, 6.0), dpi=100)
    norm = None
    if args.log:
        positive = [v for row in grid for v in row if math.isfinite(v) and v > 0]
        if positive:
            norm = matplotlib.colors.LogNorm(vmin=min(positive), vmax=max(positive))
    image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", norm=norm)
    colorbar = fig.colorbar(image, ax=ax)
    colorbar.set_label(args.metric)
    finite = [v for row in grid for v in row if math.isfinite(v)]
    if norm is not None:
        middle = math.sqrt(norm.vmin * norm.vmax)
    else:
        middle = (min(finite) + max(finite)) / 2 if finite else 0.0
    for (x, y), cell in cells.items():
        i, j = ys.index(y), xs.index(x)
        value = grid[i][j]
        label = f"{value:.3g}" if math.isfinite(value) else ""
        if cell["bad"]:
            label = (label + "\n" if label else "") + "/".join(sorted(cell["bad"]))
            ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="//",
                                       edgecolor="red", linewidth=0))
        ax.text(j, i, label, ha="center", va="center", fontsize=9,
                color="black" if math.isfinite(value) and value > middle else "white")
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    ax.set_title(args.title or f"{args.metric} over {args.x} x {args.y}")
    fig.tight_layout()

    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results)), "plots",
                                   f"{args.metric}.png")
    save_figure(fig, out)
    print(f"plot_sweep.py: wrote {out}")


if __name__ == "__main__":
    main()
