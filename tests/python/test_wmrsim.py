"""Tests the wmrsim Python module against the C++ runs: the same scenario gives the
same metrics, a Python law computing a built-in one reproduces its metrics, the loop
driven step by step matches the whole run, and bad input or a failing law raise the
CLI's messages."""

import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import wmrsim

SOURCE = pathlib.Path(os.environ["WMRSIM_SOURCE_DIR"])
BINARY = os.environ["WMRSIM_BINARY"]
CIRCLE = SOURCE / "scenarios" / "paper_circle_kinematic.yaml"
COMPARE = SOURCE / "scenarios" / "compare_controllers.yaml"


class Kanayama:
    """Kanayama et al. (1990), written here from its equations (controller/kanayama_controller.h):
    v = v_r cos e_th + kx e_x, w = w_r + v_r (ky e_y + kth sin e_th), with the error of
    the reference in the robot frame."""

    def __init__(self, kx, ky, ktheta):
        self.kx, self.ky, self.ktheta = kx, ky, ktheta

    def update(self, r, q):
        dx, dy = r.x - q.x, r.y - q.y
        c, s = math.cos(q.theta), math.sin(q.theta)
        e_x = c * dx + s * dy
        e_y = -s * dx + c * dy
        e_th = math.remainder(r.theta - q.theta, 2 * math.pi)
        v = r.u_r * math.cos(e_th) + self.kx * e_x
        w = r.w_r + r.u_r * (self.ky * e_y + self.ktheta * math.sin(e_th))
        return v, w


KANAYAMA = {"controller.type": "kanayama", "controller.gains": {"kx": 1.0, "ky": 1.0, "ktheta": 2.0}}


def test_a_run_gives_the_metrics_the_command_line_writes(tmp_path):
    sc = wmrsim.load_scenario(CIRCLE)
    res = wmrsim.run(sc)
    subprocess.run([BINARY, "run", str(CIRCLE), "--out", str(tmp_path), "--quiet"], check=True)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert res.status == summary["status"] == "ok"
    assert res.metrics == summary["metrics"]  # the same binary code: bit-identical
    assert res.steps == summary["steps"]


def test_out_writes_the_folder_the_command_line_writes(tmp_path):
    # wmrsim run without plots, frames or video writes log.csv, summary.json and report.md.
    wmrsim.run(wmrsim.load_scenario(CIRCLE), out=tmp_path / "py")
    subprocess.run([BINARY, "run", str(CIRCLE), "--out", str(tmp_path / "cli"), "--quiet"],
                   check=True)
    names = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == names
    assert "report.md" in names
    assert (tmp_path / "py" / "log.csv").read_bytes() == (tmp_path / "cli" / "log.csv").read_bytes()

    def metric_lines(folder):  # wall time aside, the reports state the same figures
        return [line for line in (folder / "report.md").read_text().splitlines()
                if line.startswith("| `")]
    assert metric_lines(tmp_path / "py") == metric_lines(tmp_path / "cli")
    assert any("rms_position_error_m" in line for line in metric_lines(tmp_path / "py"))


def test_the_log_columns_are_numpy_arrays_of_the_log_rows():
    res = wmrsim.run(wmrsim.load_scenario(CIRCLE))
    t = res.log["t"]
    assert isinstance(t, np.ndarray)
    # 20 s at 100 ms: 200 control rows and the final one.
    assert t.shape == (201,)
    assert t[-1] == pytest.approx(20.0, abs=1e-12)
    assert res.log["x"].shape == t.shape
    error = np.hypot(res.log["x_ref"] - res.log["x"], res.log["y_ref"] - res.log["y"])
    assert np.allclose(error, res.log["position_error"], atol=1e-12)
    assert res.metrics["max_position_error_m"] == pytest.approx(error.max(), abs=1e-12)


def test_overrides_change_the_scenario_before_validation():
    sc = wmrsim.load_scenario(CIRCLE, overrides={"duration": 5.0, "physics.ground_friction": 0.3})
    assert sc.duration == 5.0
    assert wmrsim.run(sc).simulated_time == pytest.approx(5.0, abs=1e-12)
    assert wmrsim.load_scenario(CIRCLE, mode="physics").mode == "physics"


def test_bad_input_raises_the_command_lines_message():
    with pytest.raises(wmrsim.InputError) as bad_value:
        wmrsim.load_scenario(CIRCLE, overrides={"physics.ground_friction": -1})
    assert str(bad_value.value) == (
        f"{CIRCLE}: overrides.physics.ground_friction: must be >= 0 (got -1)")
    with pytest.raises(wmrsim.InputError, match=r"overrides\.physics\.ground_frction: unknown key"):
        wmrsim.load_scenario(CIRCLE, overrides={"physics.ground_frction": 0.5})
    bad_file = SOURCE / "tests" / "data" / "bad" / "negative_dt.yaml"
    with pytest.raises(ValueError, match=r"negative_dt\.yaml:\d+:\d+: physics\.dt: must be > 0"):
        wmrsim.load_scenario(bad_file)
    with pytest.raises(wmrsim.InputError, match="no such file"):
        wmrsim.load_scenario(SOURCE / "scenarios" / "missing.yaml")


def test_every_problem_of_a_file_is_in_the_message(tmp_path):
    text = CIRCLE.read_text().replace("duration:", "duraton:") + "colour: red\n"
    text = text.replace("../robots/", str(SOURCE / "robots") + "/")
    (tmp_path / "two.yaml").write_text(text)
    with pytest.raises(wmrsim.InputError) as bad:
        wmrsim.load_scenario(tmp_path / "two.yaml")
    lines = str(bad.value).splitlines()
    assert len(lines) == 2, lines
    assert "duraton: unknown key, did you mean duration?" in lines[0]
    assert "colour: unknown key" in lines[1]


def test_a_law_that_never_reaches_its_path_lost_it_however_the_loop_is_driven():
    # Feed-forward alone keeps the 0.5 m start offset (error never under half of it while
    # the reference travels 20 m, forty times that offset): lost_path, as `wmrsim run`
    # says, whether wmrsim.run or Python's own loop steps it.
    class FeedForward:
        def update(self, r, q):
            return r.u_r, r.w_r

    sc = wmrsim.load_scenario(CIRCLE)
    whole = wmrsim.run(sc, controller=FeedForward())
    sim = wmrsim.Simulation(sc)
    law = FeedForward()
    while sim.advance():
        sim.command(*law.update(sim.reference, sim.pose))
    stepped = sim.result()
    assert whole.status == stepped.status == "lost_path"
    assert "never reached its path" in stepped.reason
    assert stepped.metrics == whole.metrics
    assert stepped.metrics["final_position_error_m"] == pytest.approx(0.5, abs=0.01)


def test_a_python_law_reproduces_the_built_in_law():
    # The same equations in Python and C++: identical to rounding, so the metrics of the
    # 40 s figure eight agree to 1e-9 (measured: identical, also in physics mode).
    sc = wmrsim.load_scenario(COMPARE, overrides=KANAYAMA)
    built_in = wmrsim.run(sc).metrics
    python = wmrsim.run(sc, controller=Kanayama(1.0, 1.0, 2.0)).metrics
    assert built_in.keys() == python.keys()
    for name, value in built_in.items():
        assert python[name] == pytest.approx(value, abs=1e-9, rel=1e-9), name


def test_the_loop_driven_step_by_step_matches_the_whole_run():
    sc = wmrsim.load_scenario(COMPARE, overrides=KANAYAMA)
    law = Kanayama(1.0, 1.0, 2.0)
    sim = wmrsim.Simulation(sc)
    ticks = 0
    while sim.advance():
        assert sim.t == pytest.approx(ticks * sc.control_period, abs=1e-9)
        sim.command(*law.update(sim.reference, sim.pose))
        ticks += 1
    stepped = sim.result()
    whole = wmrsim.run(sc, controller=Kanayama(1.0, 1.0, 2.0))
    assert ticks == round(sc.duration / sc.control_period)
    assert stepped.metrics == whole.metrics  # the same calls in the same order
    assert np.array_equal(stepped.log["x"], whole.log["x"])
    with pytest.raises(RuntimeError):
        sim.command(0.0, 0.0)  # the run is over


class Failing:
    def __init__(self):
        self.calls = 0

    def update(self, r, q):
        self.calls += 1
        if self.calls == 3:
            return 1 / 0
        return r.u_r, r.w_r


def test_a_law_that_raises_ends_the_run_naming_it_and_the_step():
    sc = wmrsim.load_scenario(CIRCLE)
    with pytest.raises(wmrsim.ControllerError) as failure:
        wmrsim.run(sc, controller=Failing())
    # The third call is the control tick at step 200 (t = 0.2 s at 100 ms, dt 1 ms).
    message = str(failure.value)
    assert message.startswith("controller python Failing failed at step 200 (t = 0.200000 s): ")
    assert "ZeroDivisionError" in message


def test_a_law_must_answer_two_numbers():
    class Wrong:
        def update(self, r, q):
            return "fast"

    with pytest.raises(wmrsim.ControllerError, match=r"update\(\) must return \(v, w\)"):
        wmrsim.run(wmrsim.load_scenario(CIRCLE), controller=Wrong())


PYTHON_KANAYAMA = SOURCE / "scenarios" / "python_kanayama.yaml"
LAWS = SOURCE / "tests" / "data" / "python_laws" / "laws.py"


def test_a_scenario_naming_a_python_law_runs_it_in_this_interpreter():
    # python_kanayama.yaml is compare_controllers.yaml with its law in Python: the same
    # equations as the built-in kanayama, so the same run to the last bit.
    sc = wmrsim.load_scenario(PYTHON_KANAYAMA)
    assert sc.controller == "python"
    python = wmrsim.run(sc)
    built_in = wmrsim.run(wmrsim.load_scenario(COMPARE, overrides=KANAYAMA))
    assert python.status == "ok"
    assert python.metrics == built_in.metrics
    for column in ("x", "y", "theta", "v_cmd", "w_cmd"):
        assert np.array_equal(python.log[column], built_in.log[column]), column
    # A parameter reaches the class: a weaker kx tracks differently.
    weaker = wmrsim.run(wmrsim.load_scenario(PYTHON_KANAYAMA,
                                             overrides={"controller.parameters.kx": 0.5}))
    assert weaker.metrics["rms_position_error_m"] != python.metrics["rms_position_error_m"]


def test_the_readme_block_is_the_shipped_scenarios():
    readme = (SOURCE / "tools" / "python" / "README.md").read_text()
    block = readme.split("## A Python law named by a scenario")[1].split("```yaml\n")[1]
    assert block.split("```")[0] in PYTHON_KANAYAMA.read_text()


def python_law_scenario(tmp_path, class_name, parameters=""):
    text = CIRCLE.read_text().replace("../robots/", str(SOURCE / "robots") + "/")
    law = f"  type: python\n  period: 0.1\n  module: {LAWS}\n  class: {class_name}\n{parameters}"
    start = text.index("controller:\n") + len("controller:\n")
    end = text.index("expect:")
    (tmp_path / "law.yaml").write_text(text[:start] + law + text[end:])
    return tmp_path / "law.yaml"


def test_a_scenario_law_that_raises_is_a_controller_error(tmp_path):
    sc = wmrsim.load_scenario(python_law_scenario(tmp_path, "Raiser"))
    with pytest.raises(wmrsim.ControllerError) as failure:
        wmrsim.run(sc)
    assert str(failure.value) == ("controller Raiser failed at step 200 (t = 0.200000 s): "
                                  "ZeroDivisionError: float division by zero (laws.py:39)")


def test_a_scenario_law_that_cannot_load_is_bad_input(tmp_path):
    with pytest.raises(wmrsim.InputError, match=r"law\.yaml:\d+:\d+: controller\.class: no such "
                                                r"class in laws\.py \(it defines Kanayama, "):
        wmrsim.load_scenario(python_law_scenario(tmp_path, "Kanayma"))
    with pytest.raises(wmrsim.InputError, match=r"controller\.parameters: rejected by Kanayama\(\): "
                                                r"ValueError: gains must be >= 0 \(got kx=-1\.0\)"):
        wmrsim.load_scenario(python_law_scenario(
            tmp_path, "Kanayama", "  parameters: {kx: -1, ky: 1, ktheta: 2}\n"))


def test_the_readme_example_is_the_shipped_one_and_runs():
    example = (SOURCE / "tools" / "python" / "examples" / "kanayama_law.py").read_text()
    assert example in (SOURCE / "tools" / "python" / "README.md").read_text()
    env = dict(os.environ)
    done = subprocess.run([sys.executable, "tools/python/examples/kanayama_law.py"], cwd=SOURCE, env=env,
                          capture_output=True, text=True, check=True)
    status, rms, _ = done.stdout.splitlines()[0].split()
    assert status == "ok"
    assert float(rms) < 0.3  # starts 0.5 m off the circle; measured 0.221 m over 10 s
    assert done.stdout.splitlines()[1] == "True"


def test_no_parsing_depends_on_the_locale(tmp_path):
    # Many Python programs call setlocale(LC_ALL, ...); under a comma-decimal locale C's
    # strtod reads "0.5" as 0, and every URDF was refused. The locale is compiled here
    # (Debian's locales package holds its source; LOCPATH points setlocale at it) and used
    # in a child process, so that this process keeps its own.
    localedef = subprocess.run(
        ["localedef", "-i", "de_DE", "-f", "UTF-8", str(tmp_path / "de_DE.UTF-8")],
        capture_output=True, text=True)
    if localedef.returncode not in (0, 1) or not (tmp_path / "de_DE.UTF-8").exists():
        pytest.skip("no de_DE locale source (Debian package locales): " + localedef.stderr)
    child = (
        "import locale, wmrsim\n"
        "locale.setlocale(locale.LC_ALL, 'de_DE.UTF-8')\n"
        "assert locale.localeconv()['decimal_point'] == ','\n"
        f"r = wmrsim.run(wmrsim.load_scenario({str(CIRCLE)!r}))\n"
        "print(repr(r.metrics['rms_position_error_m']))\n")
    env = dict(os.environ, LOCPATH=str(tmp_path))
    german = subprocess.run([sys.executable, "-c", child], env=env, capture_output=True, text=True)
    assert german.returncode == 0, german.stderr
    here = wmrsim.run(wmrsim.load_scenario(str(CIRCLE))).metrics["rms_position_error_m"]
    assert float(german.stdout) == here  # the same run to the bit


def test_ctrl_c_stops_a_run_at_once(tmp_path):
    # A run holds the GIL, so Python's SIGINT handler ran only once it had ended. Here
    # SIGALRM 0.3 s in raises KeyboardInterrupt as Ctrl-C does; the run must stop there: its
    # log, written as an interrupted run's is, ends far before the 200 s of physics it was
    # given (about 5 s of wall time on a quiet machine, longer on a busy one).
    physics_circle = SOURCE / "scenarios" / "paper_circle.yaml"
    child = (
        "import signal, wmrsim\n"
        "signal.signal(signal.SIGALRM, signal.default_int_handler)\n"
        f"sc = wmrsim.load_scenario({str(physics_circle)!r}, overrides={{'duration': 200.0}})\n"
        "signal.setitimer(signal.ITIMER_REAL, 0.3)\n"
        "try:\n"
        f"    wmrsim.run(sc, out={str(tmp_path)!r})\n"
        "    print('finished')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n")
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "interrupted"
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert summary["simulated_time_s"] < 100.0
