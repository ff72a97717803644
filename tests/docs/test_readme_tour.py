"""Tests that the README's commands run as written: the Quick start's test command is
the one CI calls, and the five-minute tour's commands, in order, from the repository's
root (a scratch folder linking the tree and this build, so that out/ is its own), each
exit 0 and write every out/ file the tour names."""

import json
import os
import pathlib
import re
import subprocess
import xml.etree.ElementTree as ElementTree

SOURCE = pathlib.Path(os.environ["WMRSIM_SOURCE_DIR"])
BUILD = pathlib.Path(os.environ["WMRSIM_BUILD_DIR"])
README = (SOURCE / "README.md").read_text(encoding="utf-8")


def section(heading):
    start = README.index("\n## " + heading + "\n")
    end = README.find("\n## ", start + 1)
    return README[start:end if end >= 0 else len(README)]


def commands(markdown):
    """The commands of every ```sh block, in order (a trailing backslash continues a line)."""
    found = []
    for block in re.findall(r"^```sh\n(.*?)^```$", markdown, re.MULTILINE | re.DOTALL):
        for line in block.replace("\\\n", " ").splitlines():
            if line.strip() and not line.lstrip().startswith("#"):
                found.append(" ".join(line.split()))
    return found


def test_the_quick_start_is_the_main_job_and_the_test_command_ci_runs():
    quick = commands(section("Quick start"))
    assert quick == ["tools/wmrsim run scenarios/paper_circle.yaml --plots --frames --video",
                     "tools/test"]
    ci = (SOURCE / ".ci" / "run").read_text().splitlines()
    assert quick[1] in ci  # .ci/run runs the README's test command, as written


def test_the_tour_runs_as_written_in_order(tmp_path):
    tour_text = section("Five-minute tour")
    tour = commands(tour_text)
    assert len(tour) == 4, tour
    assert tour[0] == commands(section("Quick start"))[0]  # it starts with the main job
    assert tour[1].endswith("tools/python/examples/kanayama_law.py")  # Python right after it
    assert tour[3].startswith("tools/wmrsim check scenarios/ ")  # and ends with CI's gate

    # The repository's root as the tour sees it: the tree, this build as build/release,
    # and an out/ of the test's own.
    for entry in SOURCE.iterdir():
        if entry.name not in ("build", "out"):
            (tmp_path / entry.name).symlink_to(entry)
    (tmp_path / "build").mkdir()
    (tmp_path / "build" / "release").symlink_to(BUILD)
    env = {k: v for k, v in os.environ.items() if k not in ("WMRSIM_PRESET", "PYTHONPATH")}

    printed = []
    for command in tour:
        done = subprocess.run(["bash", "-c", command], cwd=tmp_path, env=env, capture_output=True,
                              text=True, timeout=120)
        assert done.returncode == 0, f"{command}\n{done.stdout}\n{done.stderr}"
        printed.append(done.stdout)

    # Every output the tour's prose names exists.
    named = set(re.findall(r"`(out/[^`\s]+)`", tour_text))
    assert "out/paper_circle/report.md" in named and "out/check/junit.xml" in named
    missing = sorted(n for n in named if not (tmp_path / n).exists())
    assert missing == []

    run = tmp_path / "out" / "paper_circle"
    assert json.loads((run / "summary.json").read_text())["status"] == "ok"
    for output in ["plots/trajectory.png", "frames/000000.png", "video.mp4"]:
        assert (run / output).stat().st_size > 0, output

    # Python: status, RMS error and last x, then True (stepping gives the run's metrics).
    status, rms, _ = printed[1].splitlines()[0].split()
    assert status == "ok" and float(rms) < 0.3  # starts 0.5 m off the circle
    assert printed[1].splitlines()[1] == "True"

    table = (tmp_path / "out" / "compare_controllers_compare" / "comparison.md").read_text()
    for law in ("improved_smc", "classic_smc", "kanayama"):
        assert f"| {law} | ok |" in table, law

    # One passing test case per shipped scenario.
    suite = ElementTree.parse(tmp_path / "out" / "check" / "junit.xml").getroot()
    cases = suite.findall(".//testcase")
    assert len(cases) == len(list((SOURCE / "scenarios").glob("*.yaml")))
    assert not suite.findall(".//failure") and not suite.findall(".//error")
