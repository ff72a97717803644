"""What the sweep tools share: reading a results.csv and writing a figure into place."""

import csv
import os
import sys

# Runs whose metrics were measured to the end (RunStatusFacts::finished in sim/run/run_status.cc).
GOOD_STATUSES = {"ok", "threshold_missed", "lost_path"}


def fail(tool, message):
    print(f"{tool}: error: {message}", file=sys.stderr)
    sys.exit(2)


def as_number(tool, text, what):
    try:
        return float(text)
    except ValueError:
        fail(tool, f"{what}: expected a number (got {text!r})")


def load_rows(tool, path, columns):
    """The rows of a results.csv, checked to have `columns` and status."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(tool, f"{path}: {e.strerror}")
    if not rows:
        fail(tool, f"{path}: no runs")
    for key in list(columns) + ["status"]:
        if key not in rows[0]:
            fail(tool, f"{path}: no column {key} (columns: {', '.join(rows[0].keys())})")
    return rows


def save_figure(fig, out):
    """Writes `fig` as PNG under a temporary name and renames it to `out`."""
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    temp = os.path.join(os.path.dirname(os.path.abspath(out)),
                        f".{os.path.basename(out)}.{os.getpid()}.tmp")
    try:
        fig.savefig(temp, format="png")
        os.replace(temp, out)
    finally:
        if os.path.exists(temp):
            os.remove(temp)
