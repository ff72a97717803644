#!/usr/bin/env python3
"""wmrsim's performance figures (tests/bench/README.md), each a ratio against a baseline
measured in the same run, side by side, so that the machine's load hurts both alike.

    tools/dev/bench [startup] [rss] [stepping] [frames] [heavy_mesh] [sweep] [sweep1000] [check] [accuracy]

Each figure times whole processes (what a user or CI waits for) and keeps the best of
several interleaved repeats; it prints wall time and CPU time (user + system, which a
busy neighbour disturbs less). A ratio >= 1 means wmrsim is at least as fast as the
baseline (heavy_mesh's is a cost ratio: at most 1.5 is its target). MuJoCo (Debian libmujoco-dev) is a benchmark-only dependency: without it the
MuJoCo figures are skipped with a message.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("WMRSIM_BUILD_DIR", os.path.join(ROOT, "build", os.environ.get("WMRSIM_PRESET", "release")))
WMRSIM = os.path.join(BUILD, "tools", "wmrsim")
MUJOCO = os.path.join(BUILD, "tests", "bench", "mujoco_steps")
MUJOCO_ACCURACY = os.path.join(BUILD, "tests", "bench", "mujoco_accuracy")
RENDER_BENCH = os.path.join(BUILD, "tests", "bench", "render_benchmark")
BENCH = os.path.join(ROOT, "tests", "bench")
MJCF = os.path.join(BENCH, "paper_wmr.xml")
# Drive-wheel speeds of the 1 m circle at 1 m/s: (v -+ w b / 2) / r, b = 0.504 m, r = 0.085 m.
CIRCLE_WHEEL_SPEEDS = ["8.8", "14.729"]
# The libraries a headless run must not map (render/ and what only it needs).
RENDER_LIBRARIES = re.compile(r"lib(OSMesa|GL|gallium|LLVM|avcodec|avformat|avutil|swscale|x264|png16|freetype|fontconfig)\b")


class Timing:
    def __init__(self, wall, cpu, rss_kb):
        self.wall, self.cpu, self.rss_kb = wall, cpu, rss_kb


def timed(command, env=None):
    """Runs `command` to completion; its wall time, CPU time and peak RSS.

    The peak RSS comes from GNU time (Debian `time`) between this script and the command:
    Linux carries a process's RSS high-water mark across exec, so a command forked from
    Python would report Python's own RSS when it is larger; GNU time adds about 1 MB.
    """
    with tempfile.NamedTemporaryFile("r") as rss_file:
        start = time.perf_counter()
        process = subprocess.Popen(["/usr/bin/time", "-q", "-f", "%M", "-o", rss_file.name] + command,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        stderr = process.stderr.read().decode(errors="replace")
        process.stderr.close()
        rss_kb = int(rss_file.read().strip().splitlines()[-1] or 0)
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit(f"bench: {' '.join(command)} exited {code}: {stderr.strip()}")
    return Timing(wall, usage.ru_utime + usage.ru_stime, rss_kb)


def best_of(repeats, *commands):
    """The best wall and CPU time of each command over `repeats` interleaved runs."""
    best = [None] * len(commands)
    for _ in range(repeats):
        for i, command in enumerate(commands):
            t = timed(command)
            if best[i] is None:
                best[i] = t
            else:
                best[i] = Timing(min(best[i].wall, t.wall), min(best[i].cpu, t.cpu), max(best[i].rss_kb, t.rss_kb))
    return best


def have_mujoco():
    if os.access(MUJOCO, os.X_OK):
        return True
    print("  (skipped: no MuJoCo baseline; install Debian libmujoco-dev and rebuild for mujoco_steps)")
    return False


def ratio_line(name, ours, baseline, baseline_name, target):
    wall = baseline.wall / ours.wall
    cpu = baseline.cpu / ours.cpu if ours.cpu > 0 else float("inf")
    verdict = "meets" if wall >= target else "MISSES"
    print(f"  {name}: wmrsim {ours.wall * 1000:.1f} ms wall, {ours.cpu * 1000:.1f} ms CPU; "
          f"{baseline_name} {baseline.wall * 1000:.1f} ms wall, {baseline.cpu * 1000:.1f} ms CPU")
    print(f"  ratio {baseline_name} / wmrsim: {wall:.2f} wall, {cpu:.2f} CPU "
          f"(target >= {target:g}: {verdict})")


def startup(out):
    print("startup: 0.1 s kinematic run as a process vs MuJoCo load + 100 steps")
    run = [WMRSIM, "run", os.path.join(BENCH, "startup_kinematic.yaml"), "--quiet", "--out", out]
    help_only = [WMRSIM, "--help"]
    if not have_mujoco():
        ours, = best_of(20, run)
        print(f"  wmrsim {ours.wall * 1000:.1f} ms wall, {ours.cpu * 1000:.1f} ms CPU")
        return
    mujoco = [MUJOCO, MJCF, "100"] + CIRCLE_WHEEL_SPEEDS
    ours, theirs, helped = best_of(20, run, mujoco, help_only)
    ratio_line("0.1 s run", ours, theirs, "MuJoCo", 1.0)
    print(f"  wmrsim --help alone: {helped.wall * 1000:.1f} ms wall")


def rss(out):
    print("peak RSS of a headless run (VmHWM), and the libraries it maps")
    env = dict(os.environ, LD_DEBUG="files", LD_DEBUG_OUTPUT=os.path.join(out, "ld"))
    for name, scenario in [("0.1 s kinematic", "startup_kinematic.yaml"), ("20 s physics", "../../scenarios/paper_circle.yaml")]:
        command = [WMRSIM, "run", os.path.join(BENCH, scenario), "--quiet", "--out", out]
        t = timed(command)
        for f in os.listdir(out):
            if f.startswith("ld."):
                os.remove(os.path.join(out, f))
        timed(command, env)
        mapped = set()
        for f in os.listdir(out):
            if f.startswith("ld."):
                with open(os.path.join(out, f), errors="replace") as log:
                    for line in log:
                        m = re.search(r"file=(\S+)\s+\[0\];\s+needed by|file=(\S+)\s+\[0\];\s+dynamically loaded", line)
                        if m:
                            mapped.add(os.path.basename(m.group(1) or m.group(2)))
        render = sorted(lib for lib in mapped if RENDER_LIBRARIES.search(lib))
        verdict = "meets" if t.rss_kb < 30 * 1024 else "MISSES"
        print(f"  {name}: {t.rss_kb / 1024:.1f} MB peak RSS (target < 30 MB: {verdict}); "
              f"{len(mapped)} shared libraries mapped, render libraries: {', '.join(render) or 'none'}")
    if have_mujoco():
        theirs = timed([MUJOCO, MJCF, "100"] + CIRCLE_WHEEL_SPEEDS)
        print(f"  baseline: MuJoCo load + 100 steps {theirs.rss_kb / 1024:.1f} MB peak RSS")


def stepping(out):
    print("stepping: 60 s closed-loop physics run as a process vs MuJoCo load + 60,000 steps")
    run = [WMRSIM, "run", os.path.join(BENCH, "closed_loop_60s.yaml"), "--quiet", "--out", out]
    if not have_mujoco():
        ours, = best_of(3, run)
        print(f"  wmrsim {ours.wall:.3f} s wall, {ours.cpu:.3f} s CPU")
        return
    mujoco = [MUJOCO, MJCF, "60000"] + CIRCLE_WHEEL_SPEEDS
    # What the direct contact detection buys: the same run through Bullet's generic
    # collision pipeline (the same contact points and log).
    generic = run + ["--set", "physics.collision=bullet"]
    ours, theirs, bullet = best_of(3, run, mujoco, generic)
    ratio_line("60 s run", ours, theirs, "MuJoCo", 1.0)
    print(f"  the same run with Bullet's collision pipeline (physics.collision=bullet): "
          f"{bullet.wall * 1000:.1f} ms wall; direct contacts buy {bullet.wall / ours.wall:.2f}x")


def frames(out):
    print("frames: 10 s physics run with --frames --video (300 frames, 640x480) vs the serial limit")
    scenario = os.path.join(BENCH, "frames_10s.yaml")
    run = [WMRSIM, "run", scenario, "--frames", "--video", "--quiet", "--out", out]
    limit, ours, stages = None, None, ""
    for _ in range(3):  # interleaved, the best of each
        serial = subprocess.run([RENDER_BENCH, "--serial-limit", scenario],
                                check=True, capture_output=True, text=True).stdout
        wall = float(re.search(r"serial limit ([0-9.]+) s wall", serial).group(1))
        if limit is None or wall < limit:
            limit, stages = wall, serial.strip()
        t = timed(run)
        ours = t if ours is None or t.wall < ours.wall else ours
    print("  serial limit, best of 3: " + stages.replace("\n", "\n  "))
    verdict = "meets" if limit / ours.wall >= 1.5 else "MISSES"
    print(f"  wmrsim run --frames --video: {ours.wall:.3f} s wall, {ours.cpu:.3f} s CPU")
    print(f"  ratio serial limit / wmrsim: {limit / ours.wall:.2f} wall (target >= 1.5: {verdict})")


def frame_cost(scenario):
    """One 640x480 follow frame with llvmpipe on one thread (render_benchmark, 300 frames):
    (wall ms, CPU ms of the whole process, llvmpipe's thread included)."""
    printed = subprocess.run([RENDER_BENCH, scenario, "--mode", "physics", "--frame-rate-only", "--frames", "300"],
                             check=True, capture_output=True, text=True).stdout
    wall = 1000.0 / float(re.search(r"([0-9.]+) frames/s wall", printed).group(1))
    cpu = float(re.search(r"([0-9.]+) ms of process CPU a frame", printed).group(1))
    return wall, cpu


def heavy_mesh(out):
    print("heavy_mesh: frames of the paper robot with a 100,000-vertex chassis STL vs the paper robot's")
    made = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "dev", "make_heavy_robot.py"), out],
                          check=True, capture_output=True, text=True).stdout.strip()
    print(f"  {made}")
    paper = os.path.join(BENCH, "frames_10s.yaml")
    with open(paper) as f:
        text = f.read()
    heavy = os.path.join(out, "frames_10s_heavy.yaml")
    with open(heavy, "w") as f:
        f.write(text.replace("name: frames_10s", "name: frames_10s_heavy")
                .replace("robot: ../../robots/paper_wmr/paper_wmr.urdf", "robot: heavy_wmr.urdf"))
    wall, cpu = {}, {}
    for _ in range(3):  # interleaved, the best of each
        for name, scenario in (("paper", paper), ("heavy", heavy)):
            w, c = frame_cost(scenario)
            wall[name], cpu[name] = min(wall.get(name, w), w), min(cpu.get(name, c), c)
    ratio = cpu["heavy"] / cpu["paper"]
    verdict = "meets" if ratio <= 1.5 else "MISSES"
    print(f"  one frame (render, readback, overlay; llvmpipe on one thread), best of 3: paper robot "
          f"{cpu['paper']:.2f} ms CPU, {wall['paper']:.2f} ms wall; heavy {cpu['heavy']:.2f} ms CPU, "
          f"{wall['heavy']:.2f} ms wall")
    print(f"  ratio heavy / paper: {ratio:.2f} CPU (target <= 1.5: {verdict}), {wall['heavy'] / wall['paper']:.2f} wall")
    runs = {}
    for _ in range(2):
        for name, scenario in (("paper", paper), ("heavy", heavy)):
            t = timed([WMRSIM, "run", scenario, "--frames", "--video", "--quiet", "--out", os.path.join(out, name)])
            runs[name] = t if name not in runs or t.wall < runs[name].wall else runs[name]
    print(f"  wmrsim run --frames --video (300 frames, load included), best of 2: paper {runs['paper'].wall:.2f} s wall, "
          f"{runs['paper'].cpu:.2f} s CPU; heavy {runs['heavy'].wall:.2f} s wall, {runs['heavy'].cpu:.2f} s CPU: "
          f"ratio {runs['heavy'].wall / runs['paper'].wall:.2f} wall, {runs['heavy'].cpu / runs['paper'].cpu:.2f} CPU")


def sweep(out, name, jobs_list, target_line):
    results = {}
    for jobs in jobs_list:
        command = [WMRSIM, "sweep", os.path.join(BENCH, f"{name}.yaml"), "--jobs", str(jobs), "--out", os.path.join(out, f"j{jobs}")]
        results[jobs] = timed(command)
    target_line(results)


def sweep_scaling(out):
    print("sweep scaling: 60 runs of 20 s physics, --jobs 1 vs --jobs 2")

    def report(r):
        speedup = r[1].wall / r[2].wall
        same = open(os.path.join(out, "j1", "results.csv")).read() == open(os.path.join(out, "j2", "results.csv")).read()
        verdict = "meets" if speedup >= 1.9 else "MISSES"
        print(f"  --jobs 1 {r[1].wall:.2f} s, --jobs 2 {r[2].wall:.2f} s: {speedup:.2f}x "
              f"(target >= 1.9: {verdict}); tables {'byte-identical' if same else 'DIFFER'}")
    sweep(out, "sweep_scaling", [1, 2], report)


def sweep_1000(out):
    print("sweep of 1000 runs of 20 s physics, --jobs 2")

    def report(r):
        verdict = "meets" if r[2].wall <= 100 else "MISSES"
        print(f"  {r[2].wall:.1f} s wall (target <= 100 s: {verdict}): {100 / r[2].wall:.2f} of the budget's speed")
    sweep(out, "sweep_1000", [2], report)


def check_scaling(out):
    jobs = os.cpu_count() or 1
    print(f"check scaling: wmrsim check scenarios/, --jobs 1 vs --jobs {jobs} (each scenario in a process of its own)")
    scenarios = os.path.join(ROOT, "scenarios")
    best = {}
    for _ in range(2):  # interleaved, best of two
        for n in (1, jobs):
            t = timed([WMRSIM, "check", scenarios, "--jobs", str(n), "--out", os.path.join(out, f"j{n}")])
            best[n] = t if n not in best else min(best[n], t, key=lambda x: x.wall)
    records = [open(os.path.join(out, f"j{n}", "check.json")).read() for n in (1, jobs)]
    logs_same = all(
        open(os.path.join(out, "j1", d, "log.csv"), "rb").read() == open(os.path.join(out, f"j{jobs}", d, "log.csv"), "rb").read()
        for d in os.listdir(os.path.join(out, "j1")) if os.path.isfile(os.path.join(out, "j1", d, "log.csv")))
    speedup = best[1].wall / best[jobs].wall
    verdict = "meets" if speedup >= 1.7 else "MISSES"
    print(f"  --jobs 1 {best[1].wall:.2f} s, --jobs {jobs} {best[jobs].wall:.2f} s: {speedup:.2f}x "
          f"(target >= 1.7 on 2 cores: {verdict}); check.json {'identical' if records[0] == records[1] else 'DIFFERS'}, "
          f"logs {'byte-identical' if logs_same else 'DIFFER'}")


# The accuracy section: for each case, each engine's largest physics step whose metrics stay
# within ACCURACY_TOLERANCE of its own answer at ACCURACY_REFERENCE_DT.
ACCURACY_REFERENCE_DT = 0.00025  # [s]
# Steps tried after the reference, increasing: the divisors of the 100 ms control period
# (controller.period must stay a multiple of dt) from 0.5 to 50 ms [s].
ACCURACY_STEPS = [0.0005, 0.001, 0.002, 0.0025, 0.004, 0.005, 0.01, 0.02, 0.025, 0.05]
ACCURACY_TOLERANCE = 0.01  # relative to the reference's value
SAME_STEP_DT = 0.001  # [s]
VALIDATION = os.path.join(ROOT, "tests", "validation", "mujoco")


def second_half_mean_yaw_rate(log_csv):
    """The mean of the log's w over t >= half the run [rad/s]: a steady turn's rate."""
    with open(log_csv) as f:
        header = f.readline().strip().split(",")
        t_at, w_at = header.index("t"), header.index("w")
        rows = [line.split(",") for line in f if line.strip()]
    end = float(rows[-1][t_at])
    rates = [float(r[w_at]) for r in rows if float(r[t_at]) >= end / 2]
    return sum(rates) / len(rates)


def heading_turned(log_csv):
    """How far the ground-truth heading turned over the run [rad]: log.csv's theta is
    wrapped to (-pi, pi], so the steps between rows are unwrapped and summed."""
    with open(log_csv) as f:
        header = f.readline().strip().split(",")
        at = header.index("theta")
        headings = [float(line.split(",")[at]) for line in f if line.strip()]
    return sum(math.remainder(b - a, 2 * math.pi) for a, b in zip(headings, headings[1:]))


# name, scenario, MJCF twin, --set settings, metrics: (name, where from: a summary.json metric
# or a function of log.csv, absolute floor of the tolerance). The floors: 0.5 mm (two encoder
# counts of wheel travel, 2 pi 0.085 m / 2000 = 0.27 mm each) for positions, 1 mm/s for
# the lateral velocity, 1 mrad/s and 1 mrad for the turn.
ACCURACY_CASES = [
    ("paper circle", os.path.join(ROOT, "scenarios", "paper_circle.yaml"),
     os.path.join(VALIDATION, "paper_wmr.xml"), [],
     [("rms_position_error_m", "rms_position_error_m", 5e-4),
      ("final_position_error_m", "final_position_error_m", 5e-4)]),
    ("high-speed skid", os.path.join(ROOT, "scenarios", "high_speed_circle.yaml"),
     os.path.join(VALIDATION, "paper_wmr.xml"), [],
     [("rms_position_error_m", "rms_position_error_m", 5e-4),
      ("final_position_error_m", "final_position_error_m", 5e-4),
      ("max_lateral_velocity_mps", "max_lateral_velocity_mps", 1e-3)]),
    ("skid-steer turn", os.path.join(VALIDATION, "scenarios", "skid_steer_turn.yaml"),
     os.path.join(VALIDATION, "skid_steer.xml"), ["log.rate=control"],
     [("yaw_rate_2nd_half_radps", second_half_mean_yaw_rate, 1e-3),
      ("heading_turned_rad", heading_turned, 1e-3)]),
]


def accuracy_command(engine, scenario, model, settings, dt, out):
    settings = settings + [f"physics.dt={dt:g}"]
    if engine == "wmrsim":
        command = [WMRSIM, "run", scenario, "--quiet", "--out", out]
        for setting in settings:
            command += ["--set", setting]
        return command
    return [MUJOCO_ACCURACY, scenario, model, out] + settings


def accuracy_run(engine, scenario, model, settings, dt, out, metrics):
    """One run's metrics {name: value}, or None when it diverged (exit 3)."""
    command = accuracy_command(engine, scenario, model, settings, dt, out)
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode == 3:
        return None
    if done.returncode not in (0, 1):  # 1: the scenario's own expect: missed, a figure still
        sys.exit(f"bench: {' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    log_csv = os.path.join(out, "log.csv")
    return {name: (source(log_csv) if callable(source) else summary["metrics"][source])
            for name, source, _ in metrics}


def accuracy(out):
    print(f"accuracy: each engine's largest step whose metrics stay within "
          f"{ACCURACY_TOLERANCE:.0%} of its own {ACCURACY_REFERENCE_DT * 1000:g} ms answer, "
          f"and its wall time there")
    if not os.access(MUJOCO_ACCURACY, os.X_OK):
        print("  (skipped: no MuJoCo; install Debian libmujoco-dev and rebuild for mujoco_accuracy)")
        return
    engines = ("wmrsim", "MuJoCo")
    for case, scenario, model, settings, metrics in ACCURACY_CASES:
        print(f"  {case} ({os.path.relpath(scenario, ROOT)}; MuJoCo: {os.path.relpath(model, ROOT)}); "
              f"metrics {', '.join(m[0] for m in metrics)}")
        largest = {}
        for engine in engines:
            folder = os.path.join(out, engine)
            reference = accuracy_run(engine, scenario, model, settings, ACCURACY_REFERENCE_DT, folder, metrics)
            if reference is None:
                sys.exit(f"bench: {engine} diverged on {case} at the reference step")
            print(f"    {engine:6} {ACCURACY_REFERENCE_DT * 1000:5g} ms: " +
                  ", ".join(f"{name} {reference[name]:.6g}" for name, _, _ in metrics) + " (reference)")
            largest[engine] = ACCURACY_REFERENCE_DT
            within_so_far = True
            for dt in ACCURACY_STEPS:
                values = accuracy_run(engine, scenario, model, settings, dt, folder, metrics)
                if values is None:
                    print(f"    {engine:6} {dt * 1000:5g} ms: diverged")
                    break
                offs = []
                within = True
                for name, _, floor in metrics:
                    off = abs(values[name] - reference[name])
                    allowed = max(ACCURACY_TOLERANCE * abs(reference[name]), floor)
                    within = within and off <= allowed
                    relative = off / abs(reference[name]) if reference[name] != 0 else float("inf")
                    offs.append(f"{name} {values[name]:.6g} ({relative:+.2%}{'' if off <= allowed else ' OUT'})")
                within_so_far = within_so_far and within
                if within_so_far:
                    largest[engine] = dt
                print(f"    {engine:6} {dt * 1000:5g} ms: " + ", ".join(offs))
        commands = {}
        for engine in engines:
            for label, dt in (("largest", largest[engine]), ("same", SAME_STEP_DT)):
                commands[(engine, label)] = accuracy_command(engine, scenario, model, settings, dt,
                                                             os.path.join(out, f"{engine}_{label}"))
        keys = list(commands)
        best = dict(zip(keys, best_of(3, *[commands[k] for k in keys])))
        for engine in engines:
            t = best[(engine, "largest")]
            print(f"    {engine}: largest step within {ACCURACY_TOLERANCE:.0%}: {largest[engine] * 1000:g} ms, "
                  f"{t.wall * 1000:.1f} ms wall, {t.cpu * 1000:.1f} ms CPU (process, best of 3)")
        ours, theirs = best[("wmrsim", "largest")], best[("MuJoCo", "largest")]
        ours_1, theirs_1 = best[("wmrsim", "same")], best[("MuJoCo", "same")]
        print(f"    ratio MuJoCo / wmrsim at equal accuracy (each at its largest step): "
              f"{theirs.wall / ours.wall:.2f} wall, {theirs.cpu / ours.cpu:.2f} CPU; "
              f"at the same step ({SAME_STEP_DT * 1000:g} ms, wmrsim {ours_1.wall * 1000:.1f} ms, "
              f"MuJoCo {theirs_1.wall * 1000:.1f} ms): {theirs_1.wall / ours_1.wall:.2f} wall, "
              f"{theirs_1.cpu / ours_1.cpu:.2f} CPU")


SECTIONS = {"startup": startup, "rss": rss, "stepping": stepping, "frames": frames, "heavy_mesh": heavy_mesh,
            "sweep": sweep_scaling, "sweep1000": sweep_1000, "check": check_scaling,
            "accuracy": accuracy}


def main():
    names = sys.argv[1:] or list(SECTIONS)
    unknown = [n for n in names if n not in SECTIONS]
    if unknown:
        sys.exit(f"bench: unknown section {unknown[0]} (one of {', '.join(SECTIONS)})")
    print(f"wmrsim benchmarks, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    for name in names:
        with tempfile.TemporaryDirectory(prefix="wmrsim-bench-") as out:
            SECTIONS[name](out)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
