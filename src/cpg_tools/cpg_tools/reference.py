"""The trajectory-based reference gait (paper Sec. III.A) and the CPG mapping derived from it (Sec. III.B).

Pipeline: a foot locus per leg (stance: a straight line on the ground; swing: the parabola through lift-off, apex
and touch-down, by Lagrange interpolation), joint trajectories by inverse kinematics, a Fourier analysis of every
joint (paper Fig. 10), and from its first harmonic the CPG mapping: per joint a centre (mean), a gain (first-harmonic
amplitude) and a phase lead over the leg's J1, plus the gait frequency. The paper did the last step by hand; here
`derive_cpg_mapping` does it and reports how well one harmonic fits each joint.

Regenerate the committed mapping (``config/mapping_reference.yaml``) from ``config/reference_gait.yaml``::

    scripts/in_workspace.sh python -m cpg_tools.reference --out config/mapping_reference.yaml

Conventions: a leg's cycle phase is a fraction in [0, 1), 0 = touch-down; the stance lasts ``duty_factor`` of the
cycle. A joint's first harmonic is ``centre + gain * sin(2 pi phase + psi)``. ``lead_cycles`` of J2/J3 is the phase
lead of that joint over the leg's J1 oscillator, in cycles, in [0, 1). Locus coordinates are metres relative to the
leg's hip (J1/J2 axes): x forward (body), y outward, z up.
"""
from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError, finite, integer
from cpg_core.kinematics import LegGeometry, inverse_kinematics, load_leg_geometries, pitch_first_legs
from cpg_core.network import TWO_PI
from cpg_core.profile import ROLES

REFERENCE_FILE = "reference_gait.yaml"
PAPER_MAPPING_FILE = "mapping_paper.yaml"
# How a joint's centre and gain are read off its trajectory:
#   first_harmonic: centre = mean, gain = first Fourier amplitude (the best one-term fit; the default)
#   half_range:     centre = (min + max) / 2, gain = (max - min) / 2 (the paper's reading of its measured ranges)
GAIN_METHODS = ("first_harmonic", "half_range")


# ---------------------------------------------------------------------------------------------------------------
# Parameters


@dataclass(frozen=True)
class FootLocus:
    """One leg pair's foot locus relative to its hip (metres)."""
    step_length: float      # fore/aft travel of the foot per cycle
    step_height: float      # apex of the swing above the ground line
    stance_height: float    # hip axis to foot-ball centre, vertically, during stance
    neutral_x: float        # fore/aft centre of the stroke, forward positive
    lateral: float          # outward offset of the foot during stance
    swing_outward: float    # extra outward offset at the swing apex (0: a planar locus)


@dataclass(frozen=True)
class ReferenceGait:
    """A trajectory-based reference gait (see ``config/reference_gait.yaml``)."""
    name: str
    gait: str
    frequency_hz: float
    duty_factor: float
    samples_per_cycle: int
    front: FootLocus
    hind: FootLocus

    def locus(self, front: bool) -> FootLocus:
        """The foot locus of a front (True) or hind leg (the profile's leg_layout says which a leg is)."""
        return self.front if front else self.hind


def parse_reference_gait(data: dict) -> ReferenceGait:
    """Validate a reference-gait mapping (the contents of ``reference_gait.yaml``)."""
    if not isinstance(data, dict):
        raise CpgConfigError("reference gait", data, "a YAML mapping")

    def locus(key: str) -> FootLocus:
        raw = data.get(key)
        if not isinstance(raw, dict):
            raise CpgConfigError(key, raw, "a mapping with step_length_m, step_height_m, stance_height_m, "
                                           "neutral_x_m, lateral_m, swing_outward_m")
        known = {"step_length_m", "step_height_m", "stance_height_m", "neutral_x_m", "lateral_m", "swing_outward_m"}
        unknown = set(raw) - known
        if unknown:
            raise CpgConfigError(f"{key} keys", sorted(unknown), f"only {sorted(known)}")
        return FootLocus(
            step_length=finite(f"{key}.step_length_m", raw.get("step_length_m"), 0.0, 0.2),
            step_height=finite(f"{key}.step_height_m", raw.get("step_height_m"), 0.0, 0.1),
            stance_height=finite(f"{key}.stance_height_m", raw.get("stance_height_m"), 0.01, 0.2),
            neutral_x=finite(f"{key}.neutral_x_m", raw.get("neutral_x_m"), -0.2, 0.2),
            lateral=finite(f"{key}.lateral_m", raw.get("lateral_m"), -0.2, 0.2),
            swing_outward=finite(f"{key}.swing_outward_m", raw.get("swing_outward_m", 0.0), -0.1, 0.1),
        )

    samples = data.get("samples_per_cycle")
    samples = integer("samples_per_cycle", samples, 16, 65536)
    return ReferenceGait(
        name=str(data.get("name", "reference")),
        gait=str(data.get("gait", "walk")),
        frequency_hz=finite("frequency_hz", data.get("frequency_hz"), 1e-3, 50.0,
                             "a positive gait frequency in Hz, at most 50"),
        duty_factor=finite("duty_factor", data.get("duty_factor"), 0.05, 0.95, "a stance fraction in [0.05, 0.95]"),
        samples_per_cycle=samples,
        front=locus("front"),
        hind=locus("hind"),
    )


def load_reference_gait(name: str | os.PathLike = REFERENCE_FILE) -> ReferenceGait:
    """Load and validate ``reference_gait.yaml`` (or another file/path of the same schema)."""
    return parse_reference_gait(load_yaml(name))


# ---------------------------------------------------------------------------------------------------------------
# Foot locus


def lagrange_interpolate(nodes_t: Sequence[float], nodes_y: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The Lagrange polynomial through ``(nodes_t[k], nodes_y[k])`` evaluated at ``t``.

    ``nodes_y`` is ``(K,)`` or ``(K, D)``; the result is ``t.shape`` or ``t.shape + (D,)``.
    """
    nt = np.asarray(nodes_t, dtype=float)
    ny = np.asarray(nodes_y, dtype=float)
    if len(set(nt.tolist())) != len(nt):
        raise CpgConfigError("interpolation nodes", nt.tolist(), "distinct node times")
    tt = np.asarray(t, dtype=float)
    out = np.zeros(tt.shape + ny.shape[1:])
    for k in range(len(nt)):
        basis = np.ones_like(tt)
        for m in range(len(nt)):
            if m != k:
                basis = basis * (tt - nt[m]) / (nt[k] - nt[m])
        out = out + (basis[..., None] * ny[k] if ny.ndim > 1 else basis * ny[k])
    return out


def swing_nodes(locus: FootLocus) -> np.ndarray:
    """Lift-off, apex and touch-down of the swing, ``(3, 3)`` metres (hip-relative x forward, y outward, z up)."""
    half = locus.step_length / 2
    ground = -locus.stance_height
    return np.array([
        [locus.neutral_x - half, locus.lateral, ground],
        [locus.neutral_x, locus.lateral + locus.swing_outward, ground + locus.step_height],
        [locus.neutral_x + half, locus.lateral, ground],
    ])


def foot_locus(locus: FootLocus, duty_factor: float, phase: np.ndarray) -> np.ndarray:
    """Hip-relative foot positions ``phase.shape + (3,)`` for cycle phases (fractions; 0 = touch-down)."""
    ph = np.mod(np.asarray(phase, dtype=float), 1.0)
    lift_off, _, touch_down = swing_nodes(locus)
    stance = ph < duty_factor
    out = np.empty(ph.shape + (3,))
    # Stance: the foot slides backward on a straight ground line from touch-down to lift-off.
    u = ph[stance] / duty_factor
    out[stance] = touch_down + u[..., None] * (lift_off - touch_down)
    # Swing: the parabola through the three nodes, at a progress that is linear in time.
    s = (ph[~stance] - duty_factor) / (1.0 - duty_factor)
    out[~stance] = lagrange_interpolate([0.0, 0.5, 1.0], swing_nodes(locus), s)
    return out


def to_body_frame(geom: LegGeometry, hip_relative: np.ndarray) -> np.ndarray:
    """Hip-relative locus coordinates (x forward, y outward, z up) -> trunk frame."""
    side = 1.0 if geom.is_left else -1.0
    return np.asarray(geom.hip) + np.asarray(hip_relative) * np.array([1.0, side, 1.0])


# ---------------------------------------------------------------------------------------------------------------
# Joint trajectories


@dataclass(frozen=True)
class JointTrajectories:
    """Joint angles of each leg over one cycle of its own phase (uniform samples, 0 = touch-down)."""
    frequency_hz: float
    phase: np.ndarray                 # (N,) cycle fractions, uniform in [0, 1)
    angles: dict[str, np.ndarray]     # leg -> (N, 3) rad, columns j1, j2, j3
    feet: dict[str, np.ndarray] = field(default_factory=dict)   # leg -> (N, 3) hip-relative foot positions, m

    def time(self) -> np.ndarray:
        return self.phase / self.frequency_hz


def uniform_phase(samples: int) -> np.ndarray:
    return np.arange(samples) / samples


def joint_trajectories(ref: ReferenceGait, geometries: dict[str, LegGeometry] | None = None) -> JointTrajectories:
    """The reference's joint angles per leg, by inverse kinematics of its foot loci.

    Raises `cpg_core.kinematics.UnreachableTargetError` naming the leg and the first sample it cannot reach.
    """
    geoms = geometries or pitch_first_legs(load_leg_geometries())
    phase = uniform_phase(ref.samples_per_cycle)
    angles, feet = {}, {}
    for leg, geom in geoms.items():
        foot = foot_locus(ref.locus(geom.is_front), ref.duty_factor, phase)
        angles[leg] = inverse_kinematics(geom, to_body_frame(geom, foot))
        feet[leg] = foot
    return JointTrajectories(ref.frequency_hz, phase, angles, feet)


# ---------------------------------------------------------------------------------------------------------------
# Fourier analysis


@dataclass(frozen=True)
class FourierSeries:
    """``signal ~ mean + sum_k amplitude[k] * sin(2 pi k phase + phase_rad[k])``, k = 1..K (index 0 unused)."""
    mean: float
    amplitude: np.ndarray
    phase_rad: np.ndarray

    def evaluate(self, phase: np.ndarray, harmonics: int | None = None) -> np.ndarray:
        n = len(self.amplitude) - 1 if harmonics is None else harmonics
        ph = np.asarray(phase, dtype=float)
        out = np.full(ph.shape, self.mean)
        for k in range(1, n + 1):
            out = out + self.amplitude[k] * np.sin(TWO_PI * k * ph + self.phase_rad[k])
        return out


def fourier_series(samples: np.ndarray) -> FourierSeries:
    """Fourier series (sine form) of one period sampled uniformly (``samples[n]`` at phase n/N)."""
    x = np.asarray(samples, dtype=float)
    if x.ndim != 1 or len(x) < 4 or not np.all(np.isfinite(x)):
        raise CpgConfigError("periodic samples", f"shape {x.shape}", "a finite 1-D array of at least 4 samples")
    n = len(x)
    spectrum = np.fft.rfft(x)
    amplitude = 2.0 * np.abs(spectrum) / n
    amplitude[0] = 0.0
    if n % 2 == 0:
        amplitude[-1] /= 2.0  # the Nyquist bin is not doubled
    # A sin(w n + psi) has DFT bin (N A / 2) exp(i (psi - pi/2)).
    phase = np.mod(np.angle(spectrum) + np.pi / 2, TWO_PI)
    phase[0] = 0.0
    return FourierSeries(float(spectrum[0].real / n), amplitude, phase)


def amplitude_spectrum(signal: np.ndarray, sample_rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum of a record (frequencies Hz, amplitudes in the signal's units).

    The mean (0 Hz) is reported as its value; a sinusoid of amplitude A over a whole number of periods shows A.
    """
    x = np.asarray(signal, dtype=float)
    spectrum = np.fft.rfft(x)
    amp = 2.0 * np.abs(spectrum) / len(x)
    amp[0] /= 2.0
    if len(x) % 2 == 0:
        amp[-1] /= 2.0
    return np.fft.rfftfreq(len(x), 1.0 / sample_rate_hz), amp


# ---------------------------------------------------------------------------------------------------------------
# CPG mapping


@dataclass(frozen=True)
class JointFit:
    """A joint's first-harmonic model and how well it fits (angles in degrees, the mapping schema's unit)."""
    centre_deg: float
    gain_deg: float
    lead_cycles: float      # lead over the leg's J1 oscillator (0 for J1 itself)
    polarity: int           # +1, or -1 where the joint runs in anti-phase to its oscillator (hind J1)
    phase_rad: float        # first-harmonic phase psi over the leg's own cycle
    fit_error: float        # RMS residual of the one-term model (these centre/gain/phase) / the signal's range
    second_harmonic: float  # second-harmonic amplitude / first-harmonic amplitude
    range_deg: tuple[float, float]  # min, max of the trajectory


@dataclass(frozen=True)
class DerivedMapping:
    """A CPG mapping derived from joint trajectories (see `derive_cpg_mapping`)."""
    frequency_hz: float
    reference_leg: str
    fits: dict[str, dict[str, JointFit]]    # leg -> role -> fit
    j1_timing_error_cycles: dict[str, float]  # per leg: how far its J1 phase is off the gait timing (see below)
    gain_method: str = "first_harmonic"       # one of GAIN_METHODS
    profile: str = "aibo_ers7"                # the robot profile whose joints the angles are for

    def mapping_dict(self, name: str = "reference", description: str = "", tolerance_deg: float = 1e-6) -> dict:
        """The mapping in the schema of ``config/mapping_<name>.yaml`` (joints from the reference leg, per-leg
        overrides wherever another leg's fit differs by more than ``tolerance_deg`` / ``tolerance_deg`` cycles)."""
        def entry(fit: JointFit) -> dict:
            return {"centre_deg": round(fit.centre_deg, 4), "gain_deg": round(fit.gain_deg, 4),
                    "lead_cycles": round(fit.lead_cycles, 4), "polarity": fit.polarity}

        base = self.fits[self.reference_leg]
        how = ("mean and first Fourier term" if self.gain_method == "first_harmonic"
               else "mid-range and half-range, phases from the first Fourier term")
        # the profile is written so that loading the mapping for another robot is refused
        out: dict[str, Any] = {"name": name, "profile": self.profile, "description": description or
                               f"Derived from the reference gait ({how}; leg {self.reference_leg})",
                               "frequency_hz": round(self.frequency_hz, 6),
                               "joints": {role: entry(base[role]) for role in ROLES}}
        legs: dict[str, Any] = {}
        for leg, roles in self.fits.items():
            if leg == self.reference_leg:
                continue
            overrides = {}
            for role in ROLES:
                a, b = entry(roles[role]), entry(base[role])
                diff = {k: v for k, v in a.items() if abs(v - b[k]) > tolerance_deg}
                if diff:
                    overrides[role] = diff
            if overrides:
                legs[leg] = overrides
        if legs:
            out["legs"] = legs
        return out

    def write_yaml(self, path: str | os.PathLike, name: str = "reference", header: str = "") -> Path:
        """Write the mapping YAML (with an optional comment header) and return its path."""
        path = Path(path)
        text = yaml.safe_dump(self.mapping_dict(name), sort_keys=False, default_flow_style=None, width=110)
        comment = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines())
        path.write_text(comment + text, encoding="utf-8")
        return path


def _fit(signal_rad: np.ndarray, method: str) -> tuple[float, float, float, float, float]:
    """(centre, gain, phase, fit error, second/first harmonic) of one joint, degrees."""
    q = np.degrees(signal_rad)
    series = fourier_series(q)
    if method == "first_harmonic":
        centre, gain = series.mean, float(series.amplitude[1])
    else:
        centre, gain = float(q.max() + q.min()) / 2, float(q.max() - q.min()) / 2
    psi = float(series.phase_rad[1])
    residual = q - (centre + gain * np.sin(TWO_PI * uniform_phase(len(q)) + psi))
    span = float(np.ptp(q))
    error = float(np.sqrt(np.mean(residual ** 2)) / span) if span > 0 else 0.0
    second = float(series.amplitude[2] / series.amplitude[1]) if series.amplitude[1] > 0 else 0.0
    return centre, gain, psi, error, second


def derive_cpg_mapping(trajectories: JointTrajectories, reference_leg: str = "LF",
                       gain_method: str = "first_harmonic", profile: str = "aibo_ers7") -> DerivedMapping:
    """Derive the CPG mapping (paper eq. 4 and the intra-leg offsets) from joint trajectories.

    Per leg and joint: centre = mean, gain = first-harmonic amplitude (``gain_method="half_range"``: the paper's
    reading, centre = mid-range and gain = half the range), phase = first-harmonic phase. Each leg's J1
    oscillator is placed on its J1 joint; J2/J3 ``lead_cycles`` is their phase lead over it. A leg whose J1 runs
    in anti-phase to the reference leg's (the hind legs, whose J1 sense is reversed) gets J1 polarity -1; what is
    left of its J1 phase difference after that half cycle cannot be expressed by the mapping (the gait table sets
    the legs' J1 phases) and is reported as ``j1_timing_error_cycles`` (positive: the leg's J1 runs early).
    """
    if gain_method not in GAIN_METHODS:
        raise CpgConfigError("gain_method", gain_method, f"one of {list(GAIN_METHODS)}")
    if reference_leg not in trajectories.angles:
        raise CpgConfigError("reference_leg", reference_leg, f"one of {sorted(trajectories.angles)}")
    n = len(trajectories.phase)
    if not np.allclose(trajectories.phase, uniform_phase(n)):
        raise CpgConfigError("trajectory phase", "non-uniform samples", "phase[n] = n / N over one cycle")
    finite("frequency_hz", trajectories.frequency_hz, 0.0, allowed="a positive finite frequency", lo_open=True)

    series = {leg: [_fit(q[:, k], gain_method) for k in range(3)] for leg, q in trajectories.angles.items()}
    psi_ref = series[reference_leg][0][2]
    fits: dict[str, dict[str, JointFit]] = {}
    timing: dict[str, float] = {}
    for leg, per_joint in series.items():
        psi1 = per_joint[0][2]
        delta = float(np.mod(psi1 - psi_ref + np.pi, TWO_PI) - np.pi)       # (-pi, pi]
        anti = abs(delta) > np.pi / 2
        polarity = -1 if anti else 1
        # The J1 oscillator's phase: on the J1 waveform, half a cycle away if the joint is driven in anti-phase.
        theta_offset = psi1 - (np.pi if anti else 0.0)
        timing[leg] = float(np.mod(theta_offset - psi_ref + np.pi, TWO_PI) - np.pi) / (TWO_PI)
        fits[leg] = {}
        for k, role in enumerate(ROLES):
            centre, gain, psi, error, second = per_joint[k]
            q = np.degrees(trajectories.angles[leg][:, k])
            lead = 0.0 if k == 0 else float(np.mod(psi - theta_offset, TWO_PI) / (TWO_PI))
            if lead > 1.0 - 1e-9:
                lead = 0.0
            fits[leg][role] = JointFit(
                centre_deg=centre, gain_deg=gain, lead_cycles=lead, polarity=polarity if k == 0 else 1,
                phase_rad=psi, fit_error=error, second_harmonic=second, range_deg=(float(q.min()), float(q.max())))
    return DerivedMapping(trajectories.frequency_hz, reference_leg, fits, timing, gain_method, profile)


def paper_comparison(derived: DerivedMapping, paper: str | os.PathLike | dict = PAPER_MAPPING_FILE) -> dict:
    """(derived, paper) pairs for the reference leg against eq. 4 (``mapping_paper.yaml``), degrees / cycles.

    ``range_min_deg`` / ``range_max_deg`` compare the trajectory's range with eq. 4's centre -+ gain, which is
    how the paper obtained eq. 4 (from the measured ranges of its trajectories).
    """
    data = paper if isinstance(paper, dict) else load_yaml(paper)
    out = {}
    for role in ROLES:
        want = data["joints"][role]
        got = derived.fits[derived.reference_leg][role]
        c, g = float(want["centre_deg"]), float(want["gain_deg"])
        out[role] = {"centre_deg": (got.centre_deg, c), "gain_deg": (got.gain_deg, g),
                     "lead_cycles": (got.lead_cycles, float(want.get("lead_cycles", 0.0))),
                     "range_min_deg": (got.range_deg[0], c - g), "range_max_deg": (got.range_deg[1], c + g)}
    return out


def report(derived: DerivedMapping, paper: dict | None = None) -> str:
    """A readable table of the derived mapping, its fit errors and (optionally) the paper comparison."""
    lines = [f"frequency {derived.frequency_hz:.3f} Hz; gains: {derived.gain_method}; J1 oscillators on each "
             f"leg's J1, reference leg {derived.reference_leg}",
             f"{'leg':4}{'joint':6}{'centre':>9}{'gain':>9}{'lead':>8}{'pol':>5}{'range (deg)':>20}"
             f"{'fit err':>9}{'h2/h1':>7}"]
    for leg, roles in derived.fits.items():
        for role, f in roles.items():
            lines.append(f"{leg:4}{role:6}{f.centre_deg:9.3f}{f.gain_deg:9.3f}{f.lead_cycles:8.3f}{f.polarity:5d}"
                         f"{f'{f.range_deg[0]:.2f} .. {f.range_deg[1]:.2f}':>20}{100 * f.fit_error:8.2f}%"
                         f"{f.second_harmonic:7.3f}")
    lines.append("J1 timing error vs the gait table (cycles): " +
                 ", ".join(f"{leg} {v:+.4f}" for leg, v in derived.j1_timing_error_cycles.items()))
    if paper is not None:
        lines.append("vs paper eq. (4), reference leg (derived / paper / difference):")
        for role, row in paper_comparison(derived, paper).items():
            lines.append(f"  {role}: " + "; ".join(f"{k.replace('_deg', '')} {a:.2f} / {b:.2f} / {a - b:+.2f}"
                                                  for k, (a, b) in row.items()))
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m cpg_tools.reference [--reference FILE] [--out MAPPING.yaml]``: derive, print, optionally write."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", default=REFERENCE_FILE, help="reference gait YAML (name or path)")
    parser.add_argument("--out", help="write the derived mapping YAML here (e.g. config/mapping_reference.yaml)")
    parser.add_argument("--name", default="reference", help="mapping profile name written into the YAML")
    parser.add_argument("--gain", choices=GAIN_METHODS, default="first_harmonic",
                        help="how centres and gains are read off the trajectories (default: first_harmonic)")
    args = parser.parse_args(argv)
    try:
        ref = load_reference_gait(args.reference)
        derived = derive_cpg_mapping(joint_trajectories(ref), gain_method=args.gain)
    except CpgConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    try:
        paper = load_yaml(PAPER_MAPPING_FILE)
    except CpgConfigError:
        paper = None
    text = report(derived, paper)
    print(text)
    if args.out:
        header = (f"Mapping profile '{args.name}': derived automatically from the reference gait "
                  f"'{ref.name}' ({args.reference}).\nGENERATED FILE, do not edit by hand. Regenerate with:\n"
                  f"  scripts/in_workspace.sh python -m cpg_tools.reference"
                  f"{'' if args.gain == 'first_harmonic' else ' --gain ' + args.gain}"
                  f"{'' if args.name == 'reference' else ' --name ' + args.name}"
                  f" --out config/mapping_{args.name}.yaml\n\n"
                  + text)
        print(f"wrote {derived.write_yaml(args.out, args.name, header)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
