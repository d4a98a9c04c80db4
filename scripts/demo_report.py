"""The demo's report: per-gait metrics table, PNG plots and a markdown summary that links them."""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from dataclasses import dataclass
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from cpg_core.config import load_yaml  # noqa: E402
from demo_plan import Step  # noqa: E402
from demo_steering_plots import plot_cmd_vel  # noqa: E402
from demo_recorder import PICK_UP_COMMAND, Recording  # noqa: E402

LEGS = ("LF", "RF", "RH", "LH")
GAIT_COLOURS = {"walk": "tab:blue", "trot": "tab:orange", "pace": "tab:green", "bound": "tab:red"}


@dataclass
class Segment:
    """A stretch of the run between two commands, with the gait and frequency in force."""
    gait: str
    start: float
    end: float
    frequency_hz: float
    command: str


def measured_frequency(rec: Recording, start: float, end: float) -> float | None:
    """Mean oscillator frequency (Hz) over [start, end) from cpg/state's unwrapped phase, or None without data."""
    t, phase = np.asarray(rec.cpg_t, dtype=float), np.asarray(rec.cpg_phase, dtype=float)
    inside = (t >= start) & (t < end)
    if np.count_nonzero(inside) < 2:
        return None
    cycles = np.unwrap(phase[inside]) / (2.0 * math.pi)
    span = t[inside][-1] - t[inside][0]
    return float((cycles[-1] - cycles[0]) / span) if span > 0 else None


def auto_gait() -> Any:
    """What `gait: auto` picks in the demo: cpg_core.auto_gait over the steering file and the speed map of the
    mapping cpg_node runs there (its parameter file's default, for both bridges); None where auto cannot work."""
    from cpg_core.config import load_node_parameters
    from cpg_core.profile import load_robot_profile
    from cpg_core.steering import steering_for
    p = load_node_parameters("cpg_node.yaml", "cpg_node")
    return steering_for(str(p["mapping"]), load_robot_profile(p["profile"]), p["steering_file"]).auto


def segments(rec: Recording, end_t: float, settle_s: float = 0.0, auto: Any = None) -> list[Segment]:
    """The run cut at its commands. A segment's frequency is the one the CPG ran at after settle_s (cmd_vel
    drives the frequency without the parameter); recordings without cpg/state fall back to `frequency_hz`.
    After a `gait: auto` step a cmd_vel segment runs the gait ``auto`` (an AutoGait) picks for its speed, the same
    choice cpg_node makes; without one the gait in force stays."""
    out: list[Segment] = []
    command, gait = None, None   # the gait command in force, and the gait that runs
    for t, step, frequency in rec.marks:
        command = step.gait or command
        label = step.label
        if command != "auto":
            gait = command
        elif (twist := step.twist()) is not None:
            if auto is not None and twist[0] != 0.0:
                gait = auto.preferred(twist[0], gait)
            label = f"{label}, gait auto"
        elif gait is None and auto is not None:   # a plan that starts in auto: cpg_node starts in its slowest
            gait = auto.config.order[0]
        if out:
            out[-1].end = t
        out.append(Segment(gait, t, end_t, frequency, label))
    for seg in out:
        measured = measured_frequency(rec, seg.start + min(settle_s, 0.5 * (seg.end - seg.start)), seg.end)
        if measured is not None and measured > 0.0:
            seg.frequency_hz = measured
    return out


def robot_profile(profile: str | None = None):  # noqa: ANN201 - cpg_core's RobotProfile, imported late
    """The robot the demo drove: its profile (default: sim_node's default, the ERS-7)."""
    from cpg_core.profile import load_robot_profile
    return load_robot_profile(profile or "aibo_ers7")


def robot_mass_kg(profile: str | None = None) -> float:
    from sim_bridge.physics import find_urdf
    from sim_bridge.robot_model import sim_model
    root = ET.parse(find_urdf(sim_model(robot_profile(profile)).urdf)).getroot()
    return sum(float(m.get("value")) for m in root.iter("mass"))


def sim_metrics(rec: Recording, segs, settle_s: float, profile: str | None = None) -> list[dict[str, Any]]:
    from sim_bridge.metrics import compute_metrics
    a = rec.arrays()
    gaits = load_yaml("gaits.yaml")["gaits"]
    if a["odom_t"].size < 10 or a["contact_t"].size < 10:
        return []
    nominal_height = float(a["odom_xyz"][0, 2])
    mass = robot_mass_kg(profile)
    power = np.interp(a["odom_t"], a["state_t"], np.nan_to_num(a["state_power"])) if a["state_t"].size else \
        np.zeros_like(a["odom_t"])
    rows = []
    for seg in segs:
        o = (a["odom_t"] >= seg.start) & (a["odom_t"] < seg.end)
        c = (a["contact_t"] >= seg.start) & (a["contact_t"] < seg.end)
        # a window shorter than one gait cycle after the settling (the stop's hold) has no stride to measure
        if np.count_nonzero(o) < 10 or np.count_nonzero(c) < 10 or \
                seg.end - seg.start - settle_s < 1.0 / seg.frequency_hz:
            continue
        m = compute_metrics(gait=seg.gait, mapping="(cpg_node's)", frequency_hz=seg.frequency_hz,
                            expected_lags=gaits[seg.gait]["lags"], t=a["odom_t"][o] - seg.start,
                            xyz=a["odom_xyz"][o], quat=a["odom_quat"][o], power_w=power[o],
                            contact_t=a["contact_t"][c] - seg.start, contacts=a["contacts"][c],
                            nominal_height=nominal_height, mass_kg=mass, warmup_s=settle_s, friction=float("nan"))
        d = m.to_dict()
        d.update(start_s=seg.start, end_s=seg.end, command=seg.command)
        rows.append(d)
    return rows


def _fmt(x: Any, spec: str) -> str:
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def sim_table(rows: list[dict[str, Any]], t0: float) -> str:
    head = ("| segment | gait | speed m/s | lateral drift m | heading drift deg | duty LF/RF/RH/LH | "
            "lags RF/RH/LH measured (table) | fell |\n|---|---|---|---|---|---|---|---|")
    lines = [head]
    for r in rows:
        duty = "/".join(_fmt(r["duty_factor"][leg], ".2f") for leg in LEGS)
        lags = "/".join(f"{_fmt(r['footfall_lag'][leg], '.2f')} ({r['expected_lag'][leg]:.2f})" for leg in LEGS[1:])
        seg = f"{r['start_s'] - t0:.0f}-{r['end_s'] - t0:.0f} s: {r['command']} ({r['frequency_hz']:.2f} Hz)"
        lines.append(f"| {seg} | {r['gait']} | {_fmt(r['forward_speed_mps'], '+.3f')} | "
                     f"{_fmt(r['lateral_drift_m'], '+.3f')} | {_fmt(r['heading_drift_deg'], '+.1f')} | {duty} | "
                     f"{lags} | {'yes' if r['fell'] else 'no'} |")
    return "\n".join(lines)


def tracking_rows(rec: Recording, segs) -> list[dict[str, Any]]:
    """Per segment and joint: RMS of measured - target (target interpolated at the measurement times)."""
    a = rec.arrays()
    if a["state_t"].size < 10 or a["target_t"].size < 10:
        return []
    rows = []
    for seg in segs:
        s = (a["state_t"] >= seg.start) & (a["state_t"] < seg.end)
        if np.count_nonzero(s) < 5:
            continue
        tgt = np.column_stack([np.interp(a["state_t"][s], a["target_t"], a["target_q"][:, j])
                               for j in range(a["target_q"].shape[1])])
        err = np.degrees(a["state_q"][s] - tgt)
        rows.append({"gait": seg.gait, "start_s": seg.start, "end_s": seg.end, "command": seg.command,
                     "rms_error_deg": np.sqrt(np.mean(err ** 2, axis=0)).tolist(),
                     "max_error_deg": float(np.max(np.abs(err)))})
    return rows


def tracking_table(rows: list[dict[str, Any]], names: list[str], t0: float) -> str:
    lines = ["| segment | gait | RMS tracking error, worst joint (deg) | max error (deg) |", "|---|---|---|---|"]
    for r in rows:
        j = int(np.argmax(r["rms_error_deg"]))
        lines.append(f"| {r['start_s'] - t0:.0f}-{r['end_s'] - t0:.0f} s: {r['command']} | {r['gait']} | {r['rms_error_deg'][j]:.1f} "
                     f"({names[j]}) | {r['max_error_deg']:.1f} |")
    return "\n".join(lines)


def _mark_segments(ax, segs: list[Segment], t0: float) -> None:
    for seg in segs:
        ax.axvspan(seg.start - t0, seg.end - t0, color=GAIT_COLOURS.get(seg.gait, "grey"), alpha=0.08)
        ax.axvline(seg.start - t0, color="k", lw=0.6, ls=":")


def plot_joints(rec: Recording, segs, out: Path, t0: float, profile: str | None = None) -> str:
    a = rec.arrays()
    names = rec.joint_names
    prof = robot_profile(profile)   # the first leg's three joints and the last leg's j1 (ERS-7: LF and LH)
    picks = [j.name for j in prof.joints if j.leg == prof.legs[0]] + [prof.joint(prof.legs[-1], "j1").name]
    fig, axes = plt.subplots(len(picks), 2, figsize=(13, 2.2 * len(picks)), sharex="col",
                             gridspec_kw={"width_ratios": [3, 1]})
    mid = segs[1].start + 4 if len(segs) > 1 else t0 + 4
    for row, name in enumerate(picks):
        j = names.index(name)
        for col, (lo, hi) in enumerate([(a["target_t"][0], a["target_t"][-1]), (mid, mid + 2.0)]):
            ax = axes[row, col]
            tm = (a["target_t"] >= lo) & (a["target_t"] <= hi)
            ax.plot(a["target_t"][tm] - t0, np.degrees(a["target_q"][tm, j]), lw=0.8, label="target (joint_targets)")
            if a["state_t"].size:
                sm = (a["state_t"] >= lo) & (a["state_t"] <= hi)
                ax.plot(a["state_t"][sm] - t0, np.degrees(a["state_q"][sm, j]), lw=0.8,
                        label="measured (joint_states)")
            if col == 0:
                _mark_segments(ax, segs, t0)
                ax.set_ylabel(f"{name}\n(deg)")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize=8)
    axes[0, 0].set_title("Joint targets vs measured joints (whole run; gait segments shaded)")
    axes[0, 1].set_title("zoom: 2 s of the second segment")
    axes[-1, 0].set_xlabel("time (s)")
    axes[-1, 1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "joints.png", dpi=110)
    plt.close(fig)
    return "joints.png"


def _contact_bars(ax, t: np.ndarray, contacts: np.ndarray) -> None:
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.01
    for k in range(len(LEGS)):
        c = contacts[:, k].astype(bool)
        edges = np.flatnonzero(np.diff(np.r_[0, c.astype(np.int8), 0]))
        ax.broken_barh([(t[a], (t[b - 1] - t[a]) + dt) for a, b in zip(edges[::2], edges[1::2])],
                       (k - 0.4, 0.8), color="k")
    ax.set_yticks(range(len(LEGS)), LEGS)
    ax.set_ylim(len(LEGS) - 0.5, -0.5)


def plot_gait_diagram(rec: Recording, segs: list[Segment], out: Path, t0: float) -> str:
    """The last 2 s of every segment (the settled gait), one small gait diagram each."""
    a = rec.arrays()
    cols = 2
    rows = (len(segs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(13, 1.9 * rows), squeeze=False)
    for ax, seg in zip(axes.flat, segs):
        lo, hi = max(seg.start, seg.end - 2.0), seg.end
        m = (a["contact_t"] >= lo) & (a["contact_t"] < hi)
        if np.count_nonzero(m) > 1:
            _contact_bars(ax, a["contact_t"][m] - t0, a["contacts"][m])
        ax.set_xlim(lo - t0, hi - t0)
        ax.set_title(f"{seg.gait} at {seg.frequency_hz:.2f} Hz  ({seg.command}, {seg.start - t0:.0f}-{seg.end - t0:.0f} s)",
                     fontsize=9, color=GAIT_COLOURS.get(seg.gait, "k"))
        ax.set_xlabel("time (s)", fontsize=8)
    for ax in list(axes.flat)[len(segs):]:
        ax.axis("off")
    fig.suptitle("Gait diagrams from simulated foot contacts, last 2 s of each segment (black = foot on the ground)")
    fig.tight_layout()
    fig.savefig(out / "gait_diagram.png", dpi=110)
    plt.close(fig)
    return "gait_diagram.png"


def plot_path_and_speed(rec: Recording, segs, out: Path, t0: float) -> list[str]:
    a = rec.arrays()
    t, xyz = a["odom_t"], a["odom_xyz"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for seg in segs:
        m = (t >= seg.start) & (t <= seg.end)
        ax.plot(xyz[m, 0], xyz[m, 1], color=GAIT_COLOURS.get(seg.gait, "grey"), lw=2, label=seg.gait)
    ax.plot(xyz[0, 0], xyz[0, 1], "ko", label="start")
    ax.set_aspect("equal", adjustable="datalim")
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles))
    ax.legend(uniq.values(), uniq.keys())
    ax.set_xlabel("x (m, odom)")
    ax.set_ylabel("y (m, odom)")
    ax.set_title("Body path (trunk position from odom), coloured by gait")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "body_path.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(13, 3.2))
    window = 1.0  # s: speed as displacement over one second, so the stride's oscillation averages out
    if t.size > 2:
        from sim_bridge.metrics import tilt_from_quaternions
        yaw = np.unwrap(tilt_from_quaternions(a["odom_quat"])[2])
        tt = np.arange(t[0] + window, t[-1], 0.1)
        dx = np.interp(tt, t, xyz[:, 0]) - np.interp(tt - window, t, xyz[:, 0])
        dy = np.interp(tt, t, xyz[:, 1]) - np.interp(tt - window, t, xyz[:, 1])
        heading = np.interp(tt - window / 2, t, yaw)   # forward = along the trunk's heading, not odom x
        ax.plot(tt - t0, (dx * np.cos(heading) + dy * np.sin(heading)) / window, color="k", lw=1.2)
    _mark_segments(ax, segs, t0)
    top = ax.get_ylim()[1]
    for seg in segs:
        ax.text(seg.start - t0 + 0.2, top * 0.85, seg.command, fontsize=8, rotation=20,
                color=GAIT_COLOURS.get(seg.gait, "grey"))
    ax.axhline(0, color="grey", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("forward speed (m/s)")
    ax.set_title("Forward speed (along the trunk heading) over 1 s windows, gait changes marked")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "speed.png", dpi=110)
    plt.close(fig)
    return ["body_path.png", "speed.png"]


def write_report(rec: Recording, plan: list[Step], out: Path, bridge: str,
                 exit_codes: dict[str, int], settle_s: float, profile: str | None = None) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    end_t = rec.target_t[-1] if rec.target_t else 0.0
    segs = segments(rec, end_t, settle_s, auto_gait())
    t0 = segs[0].start if segs else 0.0
    plots = [plot_joints(rec, segs, out, t0, profile)] if rec.target_t else []
    ok = bool(rec.target_t) and bool(rec.state_t)
    if bridge == "sim":
        plots.append(plot_gait_diagram(rec, segs, out, t0))
        plots += plot_path_and_speed(rec, segs, out, t0)
        plots += plot_cmd_vel(rec, out, t0)
        rows = sim_metrics(rec, segs, settle_s, profile)
        table = sim_table(rows, t0)
    else:
        rows = tracking_rows(rec, segs)
        table = tracking_table(rows, rec.joint_names, t0)
    title = {"sim": "cpg_node + sim_node (PyBullet)", "aibo": "cpg_node + aibo_node + mock_urbi_server (URBI)"}[bridge]
    md = [f"# Demo report: {title}", "",
          f"{len(rec.target_t)} joint target messages, {len(rec.state_t)} joint state messages recorded.", "",
          "## Commands sent", ""] + [f"- `{s.command}` at {s.at_s:.0f} s" for s in plan] + [
          "", "## Per-segment results", "", table, ""] + ([
          f"The robot fell and was put back at its start pose (`{PICK_UP_COMMAND}`) before the command at "
          + ", ".join(f"{t - t0:.1f} s" for t in rec.resets) + "; the body path jumps back there.", ""]
          if rec.resets else []) + [
          "## Plots", ""] + [f"![{p}]({p})" for p in plots] + [
          "", f"Node exit codes: {exit_codes}", ""]
    (out / "summary.md").write_text("\n".join(md))
    return {"table": table, "plots": plots, "ok": ok,
            "json": {"bridge": bridge, "segments": rows, "exit_codes": exit_codes}}
