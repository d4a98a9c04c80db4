"""The demo report's cmd_vel part: body path against the commanded path, speed and yaw rate against the commands.

The commanded path integrates the plan's cmd_vel steps (linear.x, angular.z held from each step's mark until
the next cmd_vel step, a zero command, or the stream's end) from the body pose at the first cmd_vel step.
"""
from __future__ import annotations

import math
import shlex
from pathlib import Path

import numpy as np

from demo_plan import Step
from demo_recorder import Recording
from ros2_commands import pub_options

CMD_VEL_TIMEOUT_S = 0.5   # cpg_node's default cmd_vel_timeout_s (config/cpg_node.yaml)


def command_profile(rec: Recording) -> list[tuple[float, float, float, float]]:
    """(start, end, linear.x, angular.z) of each cmd_vel command, on the graph's clock."""
    marks = [(t, step) for t, step, _ in rec.marks]
    out = []
    for k, (t, step) in enumerate(marks):
        twist = step.twist()
        if twist is None:
            continue
        options, _ = pub_options(shlex.split(step.command)[3:])
        end = math.inf
        if "rate" in options and "times" in options:
            end = t + float(options["times"]) / float(options["rate"]) + CMD_VEL_TIMEOUT_S
        elif "rate" not in options:
            end = t + CMD_VEL_TIMEOUT_S        # a single message (a zero Twist stops at once anyway)
        later = [m for m, s in marks[k + 1:] if s.twist() is not None]
        end = min(end, later[0] if later else math.inf, rec.odom_t[-1] if rec.odom_t else end)
        out.append((t, end, *twist))
    return out


def plot_cmd_vel(rec: Recording, out: Path, t0: float) -> list[str]:
    """Two PNGs (path, speed/yaw rate) if the plan drove with cmd_vel, else none."""
    profile = command_profile(rec)
    if not profile or not rec.odom_t:
        return []
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from sim_bridge.metrics import tilt_from_quaternions

    a = rec.arrays()
    t, xyz = a["odom_t"], a["odom_xyz"]
    yaw = np.unwrap(tilt_from_quaternions(a["odom_quat"])[2])
    start, end = profile[0][0], profile[-1][1]
    dt = 0.02
    tc = np.arange(start, end, dt)
    v = np.zeros_like(tc)
    w = np.zeros_like(tc)
    for s, e, vx, wz in profile:
        m = (tc >= s) & (tc < e)
        v[m], w[m] = vx, wz
    heading = np.interp(start, t, yaw) + np.cumsum(w) * dt
    cx = np.interp(start, t, xyz[:, 0]) + np.cumsum(v * np.cos(heading)) * dt
    cy = np.interp(start, t, xyz[:, 1]) + np.cumsum(v * np.sin(heading)) * dt
    body = (t >= start) & (t <= end)

    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot(xyz[body, 0], xyz[body, 1], "k", lw=2, label="body (odom)")
    ax.plot(cx, cy, "--", color="tab:red", lw=1.5, label="commanded (integrated cmd_vel)")
    ax.plot(cx[0], cy[0], "ko")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, odom)")
    ax.set_ylabel("y (m, odom)")
    ax.set_title("cmd_vel part: body path against the commanded path")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "cmd_vel_path.png", dpi=110)
    plt.close(fig)

    window = 1.0
    tt = np.arange(start + window, end, 0.1)
    dx = np.interp(tt, t, xyz[:, 0]) - np.interp(tt - window, t, xyz[:, 0])
    dy = np.interp(tt, t, xyz[:, 1]) - np.interp(tt - window, t, xyz[:, 1])
    mid = np.interp(tt - window / 2, t, yaw)
    speed = (dx * np.cos(mid) + dy * np.sin(mid)) / window
    rate = (np.interp(tt, t, yaw) - np.interp(tt - window, t, yaw)) / window
    fig, axes = plt.subplots(2, 1, figsize=(12, 5), sharex=True)
    axes[0].plot(tt - t0, speed, "k", lw=1.2, label="measured (1 s windows)")
    axes[0].step(tc - t0, v, where="post", color="tab:red", label="cmd_vel linear.x")
    axes[0].set_ylabel("forward speed (m/s)")
    axes[1].plot(tt - t0, rate, "k", lw=1.2, label="measured (1 s windows)")
    axes[1].step(tc - t0, w, where="post", color="tab:red", label="cmd_vel angular.z")
    axes[1].set_ylabel("yaw rate (rad/s)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[0].set_title("cmd_vel part: speed and yaw rate against the commands")
    fig.tight_layout()
    fig.savefig(out / "cmd_vel_speed_yaw.png", dpi=110)
    plt.close(fig)
    return ["cmd_vel_path.png", "cmd_vel_speed_yaw.png"]
