"""Tests tools/plots/robustness_table.py on a results.csv written here: success rates and mean
RMS errors per law and level are counted as defined (ran to the end, final error within
the tolerance), and bad input exits 2."""

import csv
import os
import pathlib
import subprocess
import sys

SOURCE = pathlib.Path(os.environ["WMRSIM_SOURCE_DIR"])
TOOL = SOURCE / "tools" / "plots" / "robustness_table.py"

HEADER = ["index", "seed", "controller.type", "disturbances.0.force.1",
          "final_position_error_m", "rms_position_error_m", "status"]
ROWS = [
    # law, level, final, rms, status
    ("a", 0, 0.01, 0.1, "ok"),
    ("a", 0, 0.02, 0.3, "threshold_missed"),  # its own thresholds do not count here
    ("a", 100, 0.2, 0.5, "ok"),               # ended too far off
    ("a", 100, 0.01, 0.1, "ok"),
    ("b", 0, "", "", "diverged"),             # not a success, no RMS
    ("b", 0, 0.01, 0.2, "ok"),
    ("b", 100, 0.05, 0.4, "ok"),              # at the tolerance: a success
    ("b", 100, 0.9, 0.8, "lost_path"),        # ran to the end far off: its RMS counts
]


def write_results(folder):
    path = folder / "results.csv"
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(HEADER)
        for i, (law, level, final, rms, status) in enumerate(ROWS):
            writer.writerow([i, i, law, level, final, rms, status])
    return path


def run_tool(*args):
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True,
                          text=True)


def test_counts_successes_and_mean_rms_per_law_and_level(tmp_path):
    results = write_results(tmp_path)
    done = run_tool(results, "--level", "disturbances.0.force.1", "--tolerance", "0.05",
                    "--no-plot")
    assert done.returncode == 0, done.stderr
    table = {(r["law"], float(r["level"])): r
             for r in csv.DictReader(open(tmp_path / "robustness.csv"))}
    expected = {  # (runs, successes, mean rms of the runs that ran to the end)
        ("a", 0.0): (2, 2, 0.2), ("a", 100.0): (2, 1, 0.3),
        ("b", 0.0): (2, 1, 0.2), ("b", 100.0): (2, 1, 0.6),
    }
    assert set(table) == set(expected)
    for key, (runs, successes, rms) in expected.items():
        row = table[key]
        assert int(row["runs"]) == runs, key
        assert int(row["successes"]) == successes, key
        assert abs(float(row["success_rate"]) - successes / runs) < 1e-12, key
        assert abs(float(row["mean_rms_position_error_m"]) - rms) < 1e-12, key
    assert "| 100 | 50 % (1/2), rms 0.3 | 50 % (1/2), rms 0.6 |" in done.stdout


def test_a_missing_column_is_bad_input(tmp_path):
    results = write_results(tmp_path)
    done = run_tool(results, "--level", "no.such.key", "--no-plot")
    assert done.returncode == 2
    assert "no column no.such.key" in done.stderr
    assert not (tmp_path / "robustness.csv").exists()
