"""Regenerate the paper's figures from this implementation: ``cpg_figures --out DIR [--only 1,4,...]``.

Figures (PNG, one file each):

* fig01  one oscillator (eqs. 1-3): a step in frequency w, then a step in amplitude R
* fig04  the four basic gaits of the body network: outputs x_i (eq. 3) and gait diagrams
* fig05  walk with the LF oscillator held for 0.1 s, then released
* fig06  gait transitions: (a) walk-trot-pace, (b) trot-walk-bound, (c) a direct trot-pace switch
* fig07  the reference foot locus (parabola by Lagrange interpolation, straight stance), front and hind legs
* fig10  the LF joints of the reference gait: trajectories with their one-term fit, and their spectra
* fig12  CPG outputs of the 12-oscillator AIBO network (LocomotionController, paper mapping), LF and LH legs

Figures 1 and 4-6 use the paper's body network (``body_network`` in config/cpg_network.yaml); gait lags and
duty factors come from config/gaits.yaml; the reference gait from config/reference_gait.yaml. What is set here is
only each figure's scenario (durations, switch times, the perturbed oscillator), in ``SCENARIOS``.

Gait diagrams: a leg is drawn in stance for ``duty_factor`` of its cycle starting at the maximum of its body
oscillator's sin(theta) (with a positive J1 gain that is the foot's front-most point, i.e. touch-down).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any, Callable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from cpg_core.config import load_yaml  # noqa: E402
from cpg_core.controller import LocomotionController  # noqa: E402
from cpg_core.errors import CpgConfigError  # noqa: E402
from cpg_core.gaits import GaitTable, load_gait_table  # noqa: E402
from cpg_core.kinematics import forward_kinematics, knee_position, load_leg_geometries, pitch_first_legs  # noqa: E402
from cpg_core.network import TWO_PI, OscillatorNetwork, wrap_pi  # noqa: E402
from cpg_core.network_config import NetworkConfig, load_network_config  # noqa: E402
from cpg_core.topology import body_network  # noqa: E402
from cpg_core.transitions import PatternScheduler  # noqa: E402

from .reference import (  # noqa: E402
    PAPER_MAPPING_FILE,
    amplitude_spectrum,
    derive_cpg_mapping,
    fourier_series,
    joint_trajectories,
    load_reference_gait,
    swing_nodes,
    to_body_frame,
    uniform_phase,
)

DPI = 110
LEG_COLOURS = {"LF": "tab:blue", "RF": "tab:orange", "RH": "tab:green", "LH": "tab:red"}
LEG_STYLES = {"LF": "-", "RF": "-", "RH": "--", "LH": "--"}   # hind dashed: pairs in phase stay visible
OUTSIDE = {"loc": "upper left", "bbox_to_anchor": (1.005, 1.0), "borderaxespad": 0.0}
JOINT_LABELS = {"j1": "J1 rotator (fore/aft)", "j2": "J2 abductor (sideways)", "j3": "J3 knee"}

# Each figure's scenario. Times in seconds. Physical parameters are NOT here (they come from config/).
SCENARIOS: dict[str, dict[str, Any]] = {
    "fig01": {"dt": 0.002, "duration": 12.0, "omega_step": (4.0, 20.0), "amplitude_step": (8.0, 1.0),
              "phase0": 0.0},
    "fig04": {"dt": 0.002, "duration": 3.0, "seed": 4, "gaits": ("walk", "trot", "pace", "bound")},
    "fig05": {"dt": 0.002, "duration": 4.0, "gait": "walk", "hold_at": 1.5, "hold_for": 0.1, "oscillator": 0},
    "fig06": {"dt": 0.002, "panels": (
        ("(a) walk - trot - pace", (("walk", 0.0), ("trot", 2.0), ("pace", 4.0)), 6.0),
        ("(b) trot - walk - bound", (("trot", 0.0), ("walk", 2.0), ("bound", 4.0)), 6.0),
        ("(c) direct switch trot - pace", (("trot", 0.0), ("pace", 2.0)), 4.0))},
    "fig10": {"cycles": 8, "harmonics_shown": 8},
    "fig12": {"dt": 0.005, "settle": 2.0, "duration": 2.0, "gait": "walk", "mapping": "paper",
              "legs": ("LF", "LH")},
}


def _style() -> None:
    plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
                         "axes.grid": True, "grid.alpha": 0.3, "figure.dpi": DPI})


def _simulate_body(net: OscillatorNetwork, duration: float, dt: float,
                   before_step: Callable[[float], None] | None = None, rate: bool = False) -> dict[str, np.ndarray]:
    """Step a network, recording t, theta, r, x (eq. 3) and, with ``rate``, dtheta/dt (including t = 0)."""
    steps = int(round(duration / dt))
    t = np.arange(steps + 1) * dt
    theta = np.zeros((steps + 1, net.n))
    r = np.zeros_like(theta)
    freq = np.zeros_like(theta)
    for k in range(steps + 1):
        if k > 0:
            if before_step is not None:
                before_step(t[k - 1])
            net.step(dt)
        theta[k], r[k] = net.theta, net.r
        if rate:
            freq[k] = net.derivatives()[0]
    return {"t": t, "theta": theta, "r": r, "x": r * (1.0 + np.sin(theta)), "dtheta": freq}


def _stance(theta: np.ndarray, duty: float | np.ndarray) -> np.ndarray:
    """True where a leg is in stance: duty fraction of the cycle from the maximum of sin(theta)."""
    cycle = np.mod(theta - math.pi / 2, TWO_PI) / TWO_PI
    return cycle < duty


def _gait_diagram(ax, t: np.ndarray, theta: np.ndarray, legs: Sequence[str], duty: float | np.ndarray) -> None:
    """Stance bars per leg; ``duty`` is a number or an array like ``theta`` (duty per sample and leg)."""
    duties = np.broadcast_to(np.asarray(duty, dtype=float), theta.shape)
    for i, leg in enumerate(legs):
        st = _stance(theta[:, i], duties[:, i])
        edges = np.flatnonzero(np.diff(np.r_[0, st.astype(int), 0]))
        y = len(legs) - 1 - i
        for a, b in zip(edges[::2], edges[1::2]):
            ax.broken_barh([(t[a], t[min(b, len(t) - 1)] - t[a])], (y - 0.35, 0.7), color="0.15")
    ax.set_yticks(range(len(legs)))
    ax.set_yticklabels(list(reversed(legs)))
    ax.set_ylim(-0.6, len(legs) - 0.4)
    ax.grid(False)


def _vlines(ax, times: Sequence[float], labels: Sequence[str] | None = None, colour: str = "k") -> None:
    for k, tt in enumerate(times):
        ax.axvline(tt, color=colour, ls="--", lw=1.0, label=None if labels is None else labels[k])


def _save(fig, out: Path, name: str) -> Path:
    path = out / f"{name}.png"
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


# ---------------------------------------------------------------------------------------------------------------


def fig01(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig01"]
    b = cfg.body
    net = OscillatorNetwork(b.omega, 0.0, np.zeros((1, 1)), b.amplitude, b.mu, b.damping, method=cfg.method,
                            theta0=[sc["phase0"]], n=1)
    (t_w, new_w), (t_r, new_r) = sc["omega_step"], sc["amplitude_step"]
    done = set()

    def commands(t: float) -> None:
        if t >= t_w - 1e-12 and "w" not in done:
            net.set_omega(new_w)
            done.add("w")
        if t >= t_r - 1e-12 and "r" not in done:
            net.set_amplitude(new_r)
            done.add("r")

    rec = _simulate_body(net, sc["duration"], sc["dt"], commands, rate=True)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(11, 5.2), sharex=True, height_ratios=[2.2, 1],
                                   layout="constrained")
    ax1.plot(rec["t"], rec["x"][:, 0], color="tab:blue", lw=1.0, label=r"output $x = r\,(1 + \sin\theta)$")
    ax1.plot(rec["t"], rec["r"][:, 0], color="tab:red", lw=1.5, label="amplitude r")
    ax1.set_ylabel("x, r (dimensionless)")
    ax1.set_title(rf"Fig. 1  One oscillator: $\omega$ {b.omega:g} $\to$ {new_w:g} rad/s at {t_w:g} s, "
                  rf"R {b.amplitude:g} $\to$ {new_r:g} at {t_r:g} s ($\mu$ = {b.mu:g} 1/s)")
    _vlines(ax1, [t_w, t_r])
    ax1.legend(**OUTSIDE)
    ax2.plot(rec["t"], rec["dtheta"][:, 0], color="tab:green", lw=1.5)
    ax2.set_ylabel(r"$d\theta/dt$ (rad/s)")
    ax2.set_xlabel("time (s)")
    ax2.set_ylim(0, max(b.omega, new_w) * 1.2)
    _vlines(ax2, [t_w, t_r])
    return _save(fig, out, "fig01_oscillator_frequency_amplitude")


def fig04(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig04"]
    rng = np.random.default_rng(sc["seed"])
    theta0 = rng.uniform(0, TWO_PI, size=len(gaits.legs))
    fig, axes = plt.subplots(len(sc["gaits"]), 2, figsize=(12, 9.5), width_ratios=[2, 1], squeeze=False,
                             layout="constrained")
    for row, name in enumerate(sc["gaits"]):
        gait = gaits[name]
        rec = _simulate_body(body_network(gait, cfg.body, method=cfg.method, theta0=theta0), sc["duration"],
                             sc["dt"])
        ax, axg = axes[row]
        for i, leg in enumerate(gaits.legs):
            ax.plot(rec["t"], rec["x"][:, i], color=LEG_COLOURS.get(leg), ls=LEG_STYLES.get(leg, "-"), lw=1.3,
                    label=f"osc. {i + 1} ({leg})")
        lags = ", ".join(f"{leg} {gait.lag(leg):g}" for leg in gaits.legs)
        ax.set_title(f"{name}: lags behind LF (cycles) {lags}; started from random phases")
        ax.set_ylabel(r"output $x_i$")
        if row == 0:
            ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.12), ncols=4)
        # Gait diagram over the last two cycles (locked).
        period = TWO_PI / cfg.body.omega
        keep = rec["t"] >= rec["t"][-1] - 2 * period
        _gait_diagram(axg, rec["t"][keep], rec["theta"][keep], gaits.legs, gait.duty_factor or 0.5)
        axg.set_title(f"{name} gait diagram (black: stance, duty {gait.duty_factor or 0.5:g})")
        if row == len(sc["gaits"]) - 1:
            ax.set_xlabel("time (s)")
            axg.set_xlabel("time (s)")
    fig.suptitle(rf"Fig. 4  Four basic gaits of the body network ($\omega$ = {cfg.body.omega:g} rad/s, "
                 rf"R = {cfg.body.amplitude:g}, $\lambda$ = {cfg.body.coupling:g})")
    return _save(fig, out, "fig04_gait_patterns")


def fig05(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig05"]
    gait = gaits[sc["gait"]]
    net = body_network(gait, cfg.body, method=cfg.method)
    mask = np.zeros(net.n, dtype=bool)
    mask[sc["oscillator"]] = True
    t_hold, t_release = sc["hold_at"], sc["hold_at"] + sc["hold_for"]

    def commands(t: float) -> None:
        held = t_hold - 1e-12 <= t < t_release - 1e-12
        if held != bool(net.held[sc["oscillator"]]):
            net.hold(mask if held else np.zeros(net.n, dtype=bool))

    rec = _simulate_body(net, sc["duration"], sc["dt"], commands)
    leg = gaits.legs[sc["oscillator"]]
    # Phase error of each oscillator against the gait pattern, relative to the others' mean rhythm.
    u = rec["theta"] - gait.pattern
    ref = np.angle(np.mean(np.exp(1j * np.delete(u, sc["oscillator"], axis=1)), axis=1))
    err = np.degrees(wrap_pi(u[:, sc["oscillator"]] - ref))
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(11, 7.5), sharex=True, height_ratios=[2.2, 1.2, 1],
                                        layout="constrained")
    for i, lg in enumerate(gaits.legs):
        ax1.plot(rec["t"], rec["x"][:, i], color=LEG_COLOURS.get(lg), lw=1.1 if lg != leg else 2.2,
                 label=f"{i + 1} {lg}" + (" (held)" if lg == leg else ""))
    ax1.set_ylabel(r"output $x_i$")
    ax1.set_title(f"Fig. 5  {sc['gait']} with the {leg} oscillator held for {sc['hold_for']:g} s "
                  f"(dashed: hold at {t_hold:g} s, release at {t_release:g} s)")
    ax1.legend(**OUTSIDE)
    ax2.plot(rec["t"], err, color=LEG_COLOURS.get(leg), lw=1.5, label=f"{leg} vs the walk pattern")
    ax2.set_ylabel(f"{leg} phase error\n(deg)")
    ax2.legend(**OUTSIDE)
    _gait_diagram(ax3, rec["t"], rec["theta"], gaits.legs, gait.duty_factor or 0.5)
    ax3.set_ylabel("stance")
    ax3.set_xlabel("time (s)")
    for ax in (ax1, ax2, ax3):
        _vlines(ax, [t_hold, t_release], colour="k")
    return _save(fig, out, "fig05_walk_perturbation")


def _transition_run(cfg: NetworkConfig, gaits: GaitTable, schedule, duration: float, dt: float):
    first = gaits[schedule[0][0]]
    net = body_network(first, cfg.body, method=cfg.method)
    sched = PatternScheduler(net, [0] * net.n, first.pattern, cfg.transition)
    pending = list(schedule[1:])
    steps = int(round(duration / dt))
    t = np.arange(steps + 1) * dt
    theta = np.zeros((steps + 1, net.n))
    r = np.zeros_like(theta)
    duty = np.zeros_like(theta)
    current = first
    theta[0], r[0], duty[0] = net.theta, net.r, current.duty_factor or 0.5
    for k in range(1, steps + 1):
        if pending and t[k - 1] >= pending[0][1] - 1e-12:
            current = gaits[pending.pop(0)[0]]
            sched.switch(current.pattern)
        sched.advance(dt)
        net.step(dt)
        theta[k], r[k], duty[k] = net.theta, net.r, current.duty_factor or 0.5
    return {"t": t, "theta": theta, "x": r * (1 + np.sin(theta)), "duty": duty}


def fig06(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig06"]
    panels = sc["panels"]
    fig = plt.figure(figsize=(11, 5.0 * len(panels)), layout="constrained")
    subs = fig.subfigures(len(panels), 1, hspace=0.04)
    grid: Any = subs
    subfigures = [grid] if len(panels) == 1 else list(grid)   # one row: matplotlib returns a single SubFigure
    for sub, (title, schedule, duration) in zip(subfigures, panels):
        rec = _transition_run(cfg, gaits, schedule, duration, sc["dt"])
        ax, axl, axg = sub.subplots(3, 1, sharex=True, height_ratios=[2, 1.5, 1.1])
        switches = [tt for _, tt in schedule[1:]]
        for i, leg in enumerate(gaits.legs):
            ax.plot(rec["t"], rec["x"][:, i], color=LEG_COLOURS.get(leg), ls=LEG_STYLES.get(leg, "-"), lw=1.2,
                    label=f"osc. {i + 1} ({leg})")
        sub.suptitle(f"{title}  (switches at {', '.join(f'{s:g}' for s in switches)} s)", fontweight="bold")
        ax.set_ylabel(r"output $x_i$")
        ax.legend(**OUTSIDE)
        # Lags behind LF, unwrapped in time so that a lag moving through 0 / 1 stays one continuous line.
        lag = np.unwrap(rec["theta"][:, :1] - rec["theta"], axis=0) / TWO_PI
        lag -= np.floor(lag[0] + 1e-9)
        for i, leg in enumerate(gaits.legs[1:], start=1):
            axl.plot(rec["t"], lag[:, i], color=LEG_COLOURS.get(leg), lw=1.6, label=f"{leg} lag")
        axl.set_ylabel("lag behind LF\n(cycles, unwrapped)")
        axl.set_yticks(np.arange(math.floor(lag.min() * 4) / 4, lag.max() + 0.26, 0.25))
        axl.legend(**OUTSIDE)
        _gait_diagram(axg, rec["t"], rec["theta"], gaits.legs, rec["duty"])
        axg.set_ylabel("stance")
        for a in (ax, axl, axg):
            _vlines(a, switches)
            a.set_xlim(0, duration)
        axg.set_xlabel("time (s)")
        bounds = [tt for _, tt in schedule] + [duration]
        for (name, t0), t1 in zip(schedule, bounds[1:]):
            ax.text((t0 + t1) / 2, 1.01, name, ha="center", va="bottom", fontsize=9, fontweight="bold",
                    transform=ax.get_xaxis_transform())
    fig.suptitle(f"Fig. 6  Gait transitions by switching the phase-difference matrix (body network; the set "
                 f"point moves over {cfg.transition.duration_s:g} s)")
    return _save(fig, out, "fig06_gait_transitions")


def fig07(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    ref = load_reference_gait()
    geoms = pitch_first_legs(load_leg_geometries())
    ph = uniform_phase(ref.samples_per_cycle)
    traj = joint_trajectories(ref, geoms)
    fig, ax = plt.subplots(figsize=(11, 5.2), layout="constrained")
    marks = {"touch-down": 0.0, "lift-off": ref.duty_factor, "apex": (1 + ref.duty_factor) / 2}
    for leg in ("LF", "LH"):
        geom = geoms[leg]
        feet = to_body_frame(geom, traj.feet[leg]) * 1000
        stance = ph < ref.duty_factor
        ax.plot(feet[stance, 0], feet[stance, 2], "k-", lw=2.5, label="stance: straight line" if leg == "LF" else None)
        ax.plot(feet[~stance, 0], feet[~stance, 2], "-", color="tab:blue", lw=2.5,
                label="swing: parabola through the 3 nodes" if leg == "LF" else None)
        nodes = to_body_frame(geom, swing_nodes(ref.locus(geom.is_front))) * 1000
        ax.plot(nodes[:, 0], nodes[:, 2], "o", color="tab:red", ms=7, zorder=5,
                label="Lagrange nodes" if leg == "LF" else None)
        for name, phase in marks.items():
            k = int(round(phase * len(ph))) % len(ph)
            q = traj.angles[leg][k]
            pts = np.array([geom.hip, knee_position(geom, q), forward_kinematics(geom, q)]) * 1000
            ax.plot(pts[:, 0], pts[:, 2], "-o", color="0.55", lw=2, ms=3, zorder=1)
            ax.annotate(name, (pts[2, 0], pts[2, 2]), textcoords="offset points",
                        xytext=(0, -16 if name != "apex" else 8), ha="center", fontsize=8)
        loc = ref.locus(geom.is_front)
        ax.text(geom.hip[0] * 1000, 8, f"{leg}: step {loc.step_length * 1000:g} mm, lift "
                f"{loc.step_height * 1000:g} mm", ha="center", fontsize=9)
    hips = np.array([geoms["LH"].hip, geoms["LF"].hip]) * 1000
    ax.plot(hips[:, 0], hips[:, 2], "-", color="0.3", lw=6, solid_capstyle="round", label="trunk (hip to hip)")
    ax.plot([], [], "-o", color="0.55", lw=2, ms=3, label="leg at touch-down, apex, lift-off")
    ax.set_aspect("equal")
    ax.set_ylim(top=25)
    ax.set_xlabel("x, forward (mm, body frame)")
    ax.set_ylabel("z, up (mm)")
    ax.legend(**OUTSIDE)
    ax.set_title(f"Fig. 7  Reference foot locus '{ref.name}', left legs, side view (duty factor "
                 f"{ref.duty_factor:g}; config/reference_gait.yaml)")
    return _save(fig, out, "fig07_reference_locus")


def fig10(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig10"]
    ref = load_reference_gait()
    traj = joint_trajectories(ref)
    derived = derive_cpg_mapping(traj)
    try:
        paper = load_yaml(PAPER_MAPPING_FILE)
    except CpgConfigError:
        paper = None
    q = np.degrees(traj.angles["LF"])
    n, f0 = len(traj.phase), ref.frequency_hz
    fs = n * f0
    fig, axes = plt.subplots(3, 2, figsize=(12, 8.5), width_ratios=[1.3, 1], layout="constrained")
    t2 = np.arange(2 * n) / fs
    ph2 = np.arange(2 * n) / n
    for k, role in enumerate(("j1", "j2", "j3")):
        series = fourier_series(q[:, k])
        fit = derived.fits["LF"][role]
        ax, axs = axes[k]
        ax.plot(t2, np.tile(q[:, k], 2), color="k", lw=1.8, label="reference (IK)")
        ax.plot(t2, series.evaluate(ph2, harmonics=1), color="tab:red", lw=1.3, ls="--",
                label="first Fourier term")
        if paper is not None:
            c, g = paper["joints"][role]["centre_deg"], paper["joints"][role]["gain_deg"]
            for v in (c - g, c + g):
                ax.axhline(v, color="tab:green", ls=":", lw=1.4, label="paper range (eq. 4: centre -+ gain)"
                           if v == c - g else None)
        ax.set_ylabel(f"{JOINT_LABELS[role]} (deg)")
        lo, hi = fit.range_deg
        ax.set_title(f"LF {role}: mean {fit.centre_deg:.1f}, first-term gain {fit.gain_deg:.1f} deg (half-range "
                     f"{(hi - lo) / 2:.1f}), lead {fit.lead_cycles:.3f} cycles, fit error {100 * fit.fit_error:.1f} %",
                     fontsize=9)
        if k == 0:
            ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.1), ncols=3)
        freqs, amp = amplitude_spectrum(np.tile(q[:, k], sc["cycles"]), fs)
        keep = freqs <= (sc["harmonics_shown"] + 0.5) * f0
        axs.bar(freqs[keep], amp[keep], width=0.35 * f0 / 1.0, color="tab:blue")
        axs.set_ylabel("amplitude (deg)")
        axs.set_title(f"FFT of LF {role} ({sc['cycles']} cycles at {f0:g} Hz)")
        axs.set_xticks(np.arange(0, sc["harmonics_shown"] + 1) * f0)
        for kk in (1, 2):
            axs.annotate(f"{amp[np.argmin(abs(freqs - kk * f0))]:.1f}", (kk * f0, amp[np.argmin(abs(freqs - kk * f0))]),
                         textcoords="offset points", xytext=(0, 2), ha="center", fontsize=8)
    axes[-1][0].set_xlabel("time (s)")
    axes[-1][1].set_xlabel("frequency (Hz; the bar at 0 Hz is |mean|)")
    fig.suptitle(f"Fig. 10  LF joints of the reference gait '{ref.name}' (inverse kinematics) and their "
                 f"spectra; the first term gives the CPG mapping")
    return _save(fig, out, "fig10_reference_fft")


def fig12(out: Path, cfg: NetworkConfig, gaits: GaitTable) -> Path:
    sc = SCENARIOS["fig12"]
    ctrl = LocomotionController(mapping=sc["mapping"], gait=sc["gait"], limit_velocity=False)   # eq. (4) as published
    dt = sc["dt"]
    for _ in range(int(round(sc["settle"] / dt))):
        ctrl.step(dt)
    steps = int(round(sc["duration"] / dt))
    t = np.arange(steps) * dt
    pos = np.array([ctrl.step(dt).positions for _ in range(steps)])
    names = ctrl.joint_names
    prof = ctrl.profile
    mapping = ctrl.mapping.for_gait(sc["gait"])
    fig, axes = plt.subplots(len(sc["legs"]), 1, figsize=(12, 3.6 * len(sc["legs"])), sharex=True,
                             layout="constrained")
    colours = {"j1": "tab:blue", "j2": "tab:orange", "j3": "tab:green"}
    for ax, leg in zip(np.atleast_1d(axes), sc["legs"]):
        for role in ("j1", "j2", "j3"):
            i = prof.index(prof.joint(leg, role).name)
            centre, gain = math.degrees(mapping.centre[i]), math.degrees(mapping.gain[i])
            ax.plot(t, np.degrees(pos[:, i]), color=colours[role], lw=1.6,
                    label=f"{names[i]}\n= {centre:.2f} {'+' if mapping.polarity[i] > 0 else '-'} {gain:.2f} s")
            for v in (centre - gain, centre + gain):
                ax.axhline(v, color=colours[role], ls=":", lw=1.0)
        ax.set_ylabel("joint angle (deg)")
        ax.set_title(f"{leg} leg (dotted: centre +- gain of the mapping)")
        ax.legend(**OUTSIDE)
    np.atleast_1d(axes)[-1].set_xlabel(f"time (s, after {sc['settle']:g} s)")
    fig.suptitle(f"Fig. 12  Output of the AIBO CPG network (LocomotionController), {sc['gait']} at "
                 f"{ctrl.frequency_hz:g} Hz, mapping '{ctrl.mapping.name}' (paper eq. 4)")
    return _save(fig, out, "fig12_aibo_cpg_outputs")


FIGURES: dict[str, Callable[[Path, NetworkConfig, GaitTable], Path]] = {
    "1": fig01, "4": fig04, "5": fig05, "6": fig06, "7": fig07, "10": fig10, "12": fig12}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cpg_figures", description="Regenerate the paper's figures as PNG files.")
    parser.add_argument("--out", required=True, help="output directory (created if missing)")
    parser.add_argument("--only", default="", help=f"comma-separated figure numbers, of {', '.join(FIGURES)}")
    args = parser.parse_args(argv)
    wanted = [s.strip() for s in args.only.split(",") if s.strip()] or list(FIGURES)
    unknown = [w for w in wanted if w not in FIGURES]
    if unknown:
        print(f"error: {CpgConfigError('--only', ','.join(unknown), 'figure numbers among ' + ', '.join(FIGURES))}",
              file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    _style()
    try:
        cfg = load_network_config()
        gaits = load_gait_table()
        for key in wanted:
            print(f"wrote {FIGURES[key](out, cfg, gaits)}", flush=True)
    except CpgConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
