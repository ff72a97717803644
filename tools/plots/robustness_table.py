#!/usr/bin/python3
"""Robustness table: per law and disturbance level, the success rate and RMS error of a sweep.

    robustness_table.py RESULTS_CSV --level KEY [--law KEY] [--tolerance M] [--out DIR]

e.g. for scenarios/sweeps/push_robustness.yaml (three laws x push force x 4 draws):

    tools/wmrsim sweep scenarios/sweeps/push_robustness.yaml
    /usr/bin/python3 tools/plots/robustness_table.py out/push_robustness/results.csv \\
        --level disturbances.0.force.1 --tolerance 0.05

A run succeeds when it ran to the end without diverging (status ok, threshold_missed or
lost_path: its own expect: thresholds do not count here) and its final_position_error_m is at most
the tolerance. Per (law, level): the success rate over its runs and the mean of their
rms_position_error_m (over the runs that ran to the end). Prints the table as Markdown,
and writes DIR/robustness.csv (law, level, runs, successes, success_rate,
mean_rms_position_error_m) and DIR/plots/success_rate.png (success rate against level, a
line per law); DIR defaults to the folder of RESULTS_CSV. Run it with Debian's interpreter
(/usr/bin/python3) and python3-matplotlib.
Exit status: 0 done, 2 bad input (missing file, column or non-numeric value).
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_csv  # noqa: E402

TOOL = "robustness_table.py"
FINAL = "final_position_error_m"
RMS = "rms_position_error_m"


def aggregate(rows, law_key, level_key, tolerance, path):
    """{(law, level): {"runs", "successes", "rms"}} over the sweep's rows."""
    cells = {}
    for row in rows:
        law = row[law_key] if law_key else "law"
        level = sweep_csv.as_number(TOOL, row[level_key], f"{path}: run {row['index']}: {level_key}")
        cell = cells.setdefault((law, level), {"runs": 0, "successes": 0, "rms": []})
        cell["runs"] += 1
        if row["status"] not in sweep_csv.GOOD_STATUSES:
            continue
        final = sweep_csv.as_number(TOOL, row[FINAL], f"{path}: run {row['index']}: {FINAL}")
        rms = sweep_csv.as_number(TOOL, row[RMS], f"{path}: run {row['index']}: {RMS}")
        if math.isfinite(rms):
            cell["rms"].append(rms)
        if math.isfinite(final) and final <= tolerance:
            cell["successes"] += 1
    return cells


def mean(values):
    return sum(values) / len(values) if values else math.nan


def markdown(cells, laws, levels, level_key, tolerance):
    lines = [f"Success rate (final error <= {tolerance:g} m, no divergence) and mean RMS "
             f"position error [m], by {level_key}:", "",
             "| " + level_key + " | " + " | ".join(laws) + " |",
             "|---:|" + "---:|" * len(laws)]
    for level in levels:
        row = [f"{level:g}"]
        for law in laws:
            cell = cells.get((law, level))
            if cell is None:
                row.append("")
                continue
            rate = cell["successes"] / cell["runs"]
            row.append(f"{100 * rate:.0f} % ({cell['successes']}/{cell['runs']}), "
                       f"rms {mean(cell['rms']):.3g}")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def write_csv(cells, laws, levels, out):
    temp = f"{out}.{os.getpid()}.tmp"
    with open(temp, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["law", "level", "runs", "successes", "success_rate",
                         "mean_rms_position_error_m"])
        for law in laws:
            for level in levels:
                cell = cells.get((law, level))
                if cell is None:
                    continue
                writer.writerow([law, f"{level:.17g}", cell["runs"], cell["successes"],
                                 f"{cell['successes'] / cell['runs']:.17g}",
                                 f"{mean(cell['rms']):.17g}"])
    os.replace(temp, out)


def plot(cells, laws, levels, level_key, tolerance, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8.0, 5.0), dpi=100)
    styles = ["-", "--", ":", "-."]  # laws that coincide stay visible
    markers = ["o", "s", "^", "D", "v"]
    for i, law in enumerate(laws):
        xs = [level for level in levels if (law, level) in cells]
        ys = [100 * cells[(law, x)]["successes"] / cells[(law, x)]["runs"] for x in xs]
        ax.plot(xs, ys, linestyle=styles[i % len(styles)], marker=markers[i % len(markers)],
                markersize=9 - 1.5 * (i % 4), label=law)
    ax.set_xlabel(level_key)
    ax.set_ylabel("success rate [%]")
    ax.set_ylim(-5, 105)
    ax.grid(True, alpha=0.3)
    ax.set_title(f"Success (final error <= {tolerance:g} m, no divergence) against {level_key}")
    ax.legend()
    fig.tight_layout()
    sweep_csv.save_figure(fig, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="results.csv of a sweep (or of a merge)")
    parser.add_argument("--level", required=True, help="swept key of the disturbance magnitude")
    parser.add_argument("--law", default="controller.type",
                        help="swept key that names the law (default controller.type; '' for one)")
    parser.add_argument("--tolerance", type=float, default=0.05,
                        help="largest final position error of a success [m] (default 0.05)")
    parser.add_argument("--out", help="folder for robustness.csv and plots/ (default: the CSV's)")
    parser.add_argument("--no-plot", action="store_true", help="write no PNG")
    args = parser.parse_args()
    if not args.tolerance >= 0:
        sweep_csv.fail(TOOL, f"--tolerance: must be >= 0 (got {args.tolerance})")

    columns = [args.level, FINAL, RMS] + ([args.law] if args.law else [])
    rows = sweep_csv.load_rows(TOOL, args.results, columns)
    cells = aggregate(rows, args.law, args.level, args.tolerance, args.results)
    laws = list(dict.fromkeys(law for law, _ in cells))  # in the sweep's order
    levels = sorted({level for _, level in cells})
    print(markdown(cells, laws, levels, args.level, args.tolerance))
    out = args.out or os.path.dirname(os.path.abspath(args.results))
    os.makedirs(out, exist_ok=True)
    write_csv(cells, laws, levels, os.path.join(out, "robustness.csv"))
    if not args.no_plot:
        plot(cells, laws, levels, args.level, args.tolerance,
             os.path.join(out, "plots", "success_rate.png"))
    print(f"{TOOL}: wrote {os.path.join(out, 'robustness.csv')}")


if __name__ == "__main__":
    main()
