#!/usr/bin/python3
"""Plots of wmrsim runs (the paper's figures and more), from log.csv.

    plot_run.py run RUN_DIR
        RUN_DIR/log.csv (+ summary.json for the title) -> RUN_DIR/plots/*.png
    plot_run.py compare OUT_DIR LABEL=RUN_DIR...
        each RUN_DIR/log.csv -> OUT_DIR/plots/compare_trajectory.png, compare_error.png

Run it with Debian's interpreter (/usr/bin/python3) and python3-matplotlib: a python3
elsewhere on PATH may not see Debian's packages. Every PNG is FIG_WIDTH_PX x
FIG_HEIGHT_PX pixels and is written under a temporary name, then renamed into place.
Exit status: 0 done, 2 bad input (missing or malformed log), 4 anything else.
"""

import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display in CI
import matplotlib.pyplot as plt  # noqa: E402

# 1200 x 750 px: readable when scaled to a report's column width (fonts below are
# sized for that), the same for every figure so that reports line up.
FIG_WIDTH_PX = 1200
FIG_HEIGHT_PX = 750
DPI = 100
plt.rcParams.update({
    "font.size": 13,
    "axes.titlesize": 14,
    "axes.labelsize": 13,
    "legend.fontsize": 12,
    "lines.linewidth": 1.8,
    "axes.grid": True,
    "grid.alpha": 0.35,
})


class BadInput(Exception):
    pass


def read_log(run_dir):
    path = os.path.join(run_dir, "log.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise BadInput(f"{path}: cannot read ({e.strerror})")
    if len(rows) < 2:
        raise BadInput(f"{path}: expected a header and at least one row (got {len(rows)} lines)")
    header = rows[0]
    columns = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise BadInput(f"{path}:{line}: expected {len(header)} fields (got {len(row)})")
        for name, text in zip(header, row):
            try:
                columns[name].append(float(text))
            except ValueError:
                raise BadInput(f"{path}:{line}: {name}: not a number (got {text!r})")
    return columns


def need(log, run_dir, *names):
    missing = [n for n in names if n not in log]
    if missing:
        raise BadInput(f"{os.path.join(run_dir, 'log.csv')}: missing columns {', '.join(missing)}")


def read_summary(run_dir):
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def title_of(summary, what):
    if not summary:
        return what
    return (f"{what} - {summary.get('scenario', '?')} "
            f"({summary.get('controller', '?')}, {summary.get('mode', '?')} mode)")


def new_figure(rows=1):
    fig, axes = plt.subplots(rows, 1, sharex=rows > 1, squeeze=False,
                             figsize=(FIG_WIDTH_PX / DPI, FIG_HEIGHT_PX / DPI), dpi=DPI,
                             layout="constrained")
    return fig, [a[0] for a in axes]


def save(fig, path):
    # Same folder, then rename: a killed run never leaves half a PNG under the final name.
    temp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp")
    fig.savefig(temp, dpi=DPI, format="png")  # no bbox_inches: keep the pixel size fixed
    plt.close(fig)
    os.replace(temp, path)


def is_flat_zero(values):
    return all(v == 0.0 for v in values)


def trajectory_plot(log, summary, path):
    """Paper Fig. 2/6: expected, actual and odometry paths in the plane."""
    fig, (ax,) = new_figure()
    ax.plot(log["x_ref"], log["y_ref"], "--", color="black", label="expected (reference)")
    ax.plot(log["x"], log["y"], color="tab:blue", label="actual (ground truth)")
    ax.plot(log["x_odom"], log["y_odom"], ":", color="tab:orange", linewidth=2.2,
            label="odometry (encoders)")
    ax.plot(log["x"][0], log["y"][0], "o", color="tab:blue", label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title_of(summary, "Trajectory"))
    ax.legend(loc="best")
    save(fig, path)


def pose_error_plot(log, summary, path):
    """Paper Fig. 3/7: the tracking error in the robot frame over time."""
    fig, axes = new_figure(3)
    t = log["t"]
    for ax, name, label, unit, color in zip(
            axes, ("e_x", "e_y", "e_theta"), ("$e_x$", "$e_y$", r"$e_\theta$"),
            ("m", "m", "rad"), ("tab:blue", "tab:green", "tab:red")):
        ax.plot(t, log[name], color=color, label=label)
        ax.axhline(0.0, color="gray", linewidth=0.8)
        ax.set_ylabel(f"{label} [{unit}]")
        ax.legend(loc="upper right")
    axes[0].set_title(title_of(summary, "Pose error (robot frame)"))
    axes[-1].set_xlabel("time t [s]")
    save(fig, path)


def velocity_plot(log, summary, path, kind):
    """Paper Fig. 4/8 (linear) and 5/9 (angular): expected against actual."""
    fig, (ax,) = new_figure()
    t = log["t"]
    if kind == "linear":
        ref, cmd, true, unit, what = "v_ref", "v_cmd", "v", "m/s", "Linear velocity"
        symbol = "v"
    else:
        ref, cmd, true, unit, what = "w_ref", "w_cmd", "w", "rad/s", "Angular velocity"
        symbol = r"\omega"
    ax.plot(t, log[ref], "--", color="black", label=f"expected ${symbol}_r$ (reference)")
    ax.step(t, log[cmd], where="post", color="tab:orange", alpha=0.85,
            label=f"commanded ${symbol}$ (after limits)")
    ax.plot(t, log[true], color="tab:blue", label=f"actual ${symbol}$")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(f"${symbol}$ [{unit}]")
    ax.set_title(title_of(summary, what))
    ax.legend(loc="best")
    save(fig, path)


def sliding_surface_plot(log, summary, path):
    fig, axes = new_figure(2)
    t = log["t"]
    axes[0].plot(t, log["s1"], color="tab:purple", label="$s_1$")
    axes[0].set_ylabel("$s_1$ [m]")
    axes[1].plot(t, log["s2"], color="tab:brown", label="$s_2$")
    axes[1].set_ylabel("$s_2$ [rad]")
    for ax in axes:
        ax.axhline(0.0, color="gray", linewidth=0.8)
        ax.legend(loc="upper right")
    note = " (this law has no sliding surfaces)" if is_flat_zero(log["s1"] + log["s2"]) else ""
    axes[0].set_title(title_of(summary, "Sliding surfaces") + note)
    axes[-1].set_xlabel("time t [s]")
    save(fig, path)


def slip_plot(log, summary, path):
    fig, axes = new_figure(2)
    t = log["t"]
    axes[0].plot(t, log["v_lat"], color="tab:red", label="lateral velocity $v_{lat}$")
    axes[0].set_ylabel("$v_{lat}$ [m/s]")
    axes[1].plot(t, log["slip_l"], color="tab:blue", label="left wheel")
    axes[1].plot(t, log["slip_r"], color="tab:orange", label="right wheel")
    axes[1].set_ylabel("slip ratio [-]")
    for ax in axes:
        ax.legend(loc="upper right")
    flat = is_flat_zero(log["v_lat"] + log["slip_l"] + log["slip_r"])
    note = " (none: kinematic model)" if flat and summary.get("mode") == "kinematic" else ""
    axes[0].set_title(title_of(summary, "Lateral velocity and slip") + note)
    axes[-1].set_xlabel("time t [s]")
    save(fig, path)


def motor_current_plot(log, summary, path):
    fig, (ax,) = new_figure()
    t = log["t"]
    ax.plot(t, log["motor_current_l"], color="tab:blue", label="left motor")
    ax.plot(t, log["motor_current_r"], color="tab:orange", label="right motor")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("armature current [A]")
    flat = is_flat_zero(log["motor_current_l"] + log["motor_current_r"])
    note = " (none: kinematic model)" if flat and summary.get("mode") == "kinematic" else ""
    ax.set_title(title_of(summary, "Motor currents") + note)
    ax.legend(loc="best")
    save(fig, path)


# File name -> what draws it; report.md lists them in this order.
RUN_PLOTS = (
    ("trajectory.png", trajectory_plot,
     ("x", "y", "x_ref", "y_ref", "x_odom", "y_odom")),
    ("pose_error.png", pose_error_plot, ("t", "e_x", "e_y", "e_theta")),
    ("linear_velocity.png", lambda l, s, p: velocity_plot(l, s, p, "linear"),
     ("t", "v_ref", "v_cmd", "v")),
    ("angular_velocity.png", lambda l, s, p: velocity_plot(l, s, p, "angular"),
     ("t", "w_ref", "w_cmd", "w")),
    ("sliding_surfaces.png", sliding_surface_plot, ("t", "s1", "s2")),
    ("slip.png", slip_plot, ("t", "v_lat", "slip_l", "slip_r")),
    ("motor_currents.png", motor_current_plot, ("t", "motor_current_l", "motor_current_r")),
)


def plot_run(run_dir):
    log = read_log(run_dir)
    for _, _, columns in RUN_PLOTS:
        need(log, run_dir, *columns)
    summary = read_summary(run_dir)
    plots = os.path.join(run_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    for name, draw, _ in RUN_PLOTS:
        draw(log, summary, os.path.join(plots, name))


def plot_compare(out_dir, runs):
    logs = []
    for spec in runs:
        label, sep, run_dir = spec.partition("=")
        if not sep or not label or not run_dir:
            raise BadInput(f"expected LABEL=RUN_DIR (got {spec!r})")
        log = read_log(run_dir)
        need(log, run_dir, "t", "x", "y", "x_ref", "y_ref", "position_error", "e_theta")
        logs.append((label, log))
    plots = os.path.join(out_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    fig, (ax,) = new_figure()
    ref = logs[0][1]
    ax.plot(ref["x_ref"], ref["y_ref"], "--", color="black", label="expected (reference)")
    for i, (label, log) in enumerate(logs):
        ax.plot(log["x"], log["y"], color=colors[i % len(colors)], label=label)
    ax.plot(ref["x"][0], ref["y"][0], "o", color="gray", label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("Trajectory by controller (same scenario)")
    ax.legend(loc="best")
    save(fig, os.path.join(plots, "compare_trajectory.png"))

    fig, axes = new_figure(2)
    for i, (label, log) in enumerate(logs):
        color = colors[i % len(colors)]
        axes[0].plot(log["t"], log["position_error"], color=color, label=label)
        axes[1].plot(log["t"], [abs(v) for v in log["e_theta"]], color=color, label=label)
    axes[0].set_ylabel("position error [m]")
    axes[1].set_ylabel(r"heading error $|e_\theta|$ [rad]")
    axes[0].set_title("Tracking error by controller (same scenario)")
    axes[-1].set_xlabel("time t [s]")
    for ax in axes:
        ax.legend(loc="upper right")
    save(fig, os.path.join(plots, "compare_error.png"))


def main(argv):
    try:
        if len(argv) == 3 and argv[1] == "run":
            plot_run(argv[2])
        elif len(argv) >= 4 and argv[1] == "compare":
            plot_compare(argv[2], argv[3:])
        else:
            raise BadInput("usage: plot_run.py run RUN_DIR | compare OUT_DIR LABEL=RUN_DIR...")
    except BadInput as e:
        print(f"wmrsim: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - one line, not a traceback, for the CLI
        print(f"wmrsim: internal error: plot_run.py: {type(e).__name__}: {e}", file=sys.stderr)
        return 4
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
