"""Leg kinematics: forward kinematics and closed-form 3-DOF inverse kinematics per leg.

A robot profile names its geometry file (``leg_geometry``). Its ``chain`` says which joint comes first:
``pitch_first`` (the default: the AIBO ERS-7, this module) or ``abduction_first`` (the Unitree A1, the MIT Mini
Cheetah: cpg_core.abduction_chain). The functions below take either kind of leg.

The ERS-7's geometry comes from ``config/aibo_ers7_geometry.yaml`` (the same file the simulator's URDF is built
from), joint senses from the robot profile ``config/aibo_ers7.yaml``:

* J1 (rotator) turns about body y and is the proximal joint; positive swings a front leg forward and a hind leg
  backward.
* J2 (abductor) turns about the J1-rotated x axis; positive moves the foot outward.
* J3 (knee) turns about the thigh's y axis; positive bends the knee, which moves a front foot forward (elbow
  pointing back) and a hind foot backward (knee pointing forward).

All of this is expressed in a per-leg frame whose x axis points the way a positive J1 swings the foot (forward for
front legs, backward for hind legs), y points outward and z up, origin at the J1/J2 axes. A body-frame point
(x forward, y left, z up, origin at the trunk centre) is ``hip + diag(sx, sy, 1) @ p_leg`` with sx = +1 front /
-1 hind and sy = +1 left / -1 right. In that frame all four legs have the same equations; only the lengths differ
between front and hind. Lengths are metres, angles radians.

Inverse kinematics has two knee branches and two abductor branches for every reachable point; we return the bent
knee (at or beyond the angle where the leg is straightest, `LegGeometry.straight_knee`) and the abductor branch in
which the foot stays below the J2 axis (J2 short of about 85 deg, where the shank would point sideways), which is
the configuration the AIBO walks and stands in. A point that cannot be
reached, or whose solution breaks a joint limit, raises `UnreachableTargetError` naming the leg, the point and
why; no NaN is ever returned.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Union, cast

import numpy as np

from .abduction_chain import KNEE_BRANCHES, AbductionFirstLeg
from .abduction_chain import solve as _solve_abduction_first
from .config import load_yaml
from .errors import CpgConfigError, finite
from .network import TWO_PI
from .profile import RobotProfile, load_robot_profile

GEOMETRY_FILE = "aibo_ers7_geometry.yaml"
CHAINS = ("pitch_first", "abduction_first")
# Tolerance on the reach tests, so points computed by FK at the edge of the workspace stay reachable.
_REACH_EPS = 1e-9


class UnreachableTargetError(CpgConfigError):
    """A foot position the leg cannot reach (or only with a joint beyond its limits)."""


@dataclass(frozen=True)
class LegGeometry:
    """One leg's link lengths in its own leg frame (metres, radians). See the module docstring."""
    leg: str
    hip: tuple[float, float, float]   # J1/J2 axes in the body frame
    thigh_length: float               # J2 axis to knee, straight down at zero angles
    thigh_fore_aft: float             # knee offset along the leg frame's x (J1-positive direction)
    thigh_outward: float              # knee offset outward
    shank_length: float               # knee to foot-ball centre
    shank_angle: float                # shank direction at knee = 0, in the knee's positive sense (rad)
    lower: tuple[float, float, float]  # joint limits j1, j2, j3 (rad), from the robot profile
    upper: tuple[float, float, float]
    is_front: bool                    # from the profile's leg_layout
    is_left: bool

    @property
    def mirror(self) -> np.ndarray:
        """diag(sx, sy, 1) as a vector: leg frame -> body frame axes."""
        return np.array([1.0 if self.is_front else -1.0, 1.0 if self.is_left else -1.0, 1.0])

    # what `inverse_kinematics` says of a point too far sideways
    lateral_reach = "a lateral offset the abductor can reach (|outward| <= the leg's length in the y-z plane)"

    def solve(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint angles for leg-frame points ``p`` (..., 3); see `_solve`."""
        return _solve(p, self.thigh_fore_aft, self.thigh_outward, self.thigh_length, self.shank_length,
                      self.shank_angle)

    @property
    def straight_knee(self) -> float:
        """Knee angle at which the hip-to-foot distance is largest (the two IK branches meet here)."""
        return math.atan2(self.thigh_fore_aft, self.thigh_length) - self.shank_angle

    def reach(self) -> tuple[float, float]:
        """Smallest and largest hip-to-foot distance over all knee angles (metres, limits ignored)."""
        rho = math.hypot(self.thigh_fore_aft, self.thigh_length)
        base = self.thigh_fore_aft ** 2 + self.thigh_outward ** 2 + self.thigh_length ** 2 + self.shank_length ** 2
        return (math.sqrt(max(base - 2 * self.shank_length * rho, 0.0)),
                math.sqrt(base + 2 * self.shank_length * rho))


def _positive(where: str, value: Any) -> float:
    return finite(where, value, 0.0, allowed="a positive finite length in metres", lo_open=True)


def load_leg_geometries(geometry: str | os.PathLike | dict | None = None,
                        profile: RobotProfile | str = "aibo_ers7") -> dict[str, "Leg"]:
    """Read the leg geometry (file name, path or already-loaded dict; None: the profile's ``leg_geometry``) and
    the profile's limits, per leg."""
    prof = profile if isinstance(profile, RobotProfile) else load_robot_profile(profile)
    if geometry is None:
        if prof.leg_geometry is None:
            raise CpgConfigError(f"profile {prof.name} leg_geometry", None,
                                 "a geometry file name (link lengths of the legs) in the robot profile")
        geometry = prof.leg_geometry
    data = geometry if isinstance(geometry, dict) else load_yaml(geometry)
    try:
        hip = data["hip_offset"]
        thigh = data["thigh"]
        shank = data["shank"]
    except (KeyError, TypeError) as exc:
        raise CpgConfigError("leg geometry", str(exc), "hip_offset, thigh and shank sections") from exc
    chain = data.get("chain", "pitch_first")
    if chain not in CHAINS:
        raise CpgConfigError("leg geometry chain", chain, f"one of {list(CHAINS)}")
    hx, hy = _positive("hip_offset.x", hip.get("x")), _positive("hip_offset.y", hip.get("y"))
    legs: dict[str, Leg] = {}
    thigh_length = _positive("thigh.length", thigh.get("length"))
    for leg in prof.legs:
        front = prof.is_front(leg)
        joints = [prof.joint(leg, role) for role in ("j1", "j2", "j3")]
        hip_xyz = (hx * prof.fore_sign(leg), hy * prof.side_sign(leg), 0.0)
        lower = (joints[0].lower, joints[1].lower, joints[2].lower)
        upper = (joints[0].upper, joints[1].upper, joints[2].upper)
        if chain == "abduction_first":
            legs[leg] = AbductionFirstLeg(
                leg=leg, hip=hip_xyz,
                abduction_offset=finite("abduction_offset_m", data.get("abduction_offset_m"), 0.0,
                                        allowed="a length in metres >= 0"),
                thigh_length=thigh_length, shank_length=_positive("shank.length", shank.get("length")),
                sense=_joint_sense(data.get("joint_sense")), knee_sign=_knee_branch(data.get("knee_points")),
                lower=lower, upper=upper, is_front=front, is_left=prof.is_left(leg))
            continue
        end = "front" if front else "hind"
        part = shank.get(end) or {}
        legs[leg] = LegGeometry(
            leg=leg, hip=hip_xyz, thigh_length=thigh_length,
            thigh_fore_aft=finite("thigh.fore_aft", thigh.get("fore_aft")),
            thigh_outward=finite("thigh.outward", thigh.get("outward")),
            shank_length=_positive(f"shank.{end}.length", part.get("length")),
            shank_angle=math.radians(finite(f"shank.{end}.angle_deg", part.get("angle_deg"))),
            lower=lower, upper=upper, is_front=front, is_left=prof.is_left(leg))
    return legs


def pitch_first_legs(legs: dict[str, "Leg"]) -> dict[str, LegGeometry]:
    """The legs of a pitch-first (ERS-7) chain, for the tools written for it; another chain is refused."""
    if not all(isinstance(g, LegGeometry) for g in legs.values()):
        raise CpgConfigError("leg geometry chain", "abduction_first", "a pitch_first chain (the AIBO ERS-7's)")
    return cast(dict[str, LegGeometry], legs)


def _joint_sense(raw: Any) -> tuple[float, float, float]:
    allowed = "a mapping {j1: 1 or -1, j2: 1 or -1, j3: 1 or -1} (URDF angle = sense x standard angle)"
    if not isinstance(raw, dict) or set(raw) != {"j1", "j2", "j3"} or any(raw[r] not in (1, -1) for r in raw):
        raise CpgConfigError("leg geometry joint_sense", raw, allowed)
    return (float(raw["j1"]), float(raw["j2"]), float(raw["j3"]))


def _knee_branch(raw: Any) -> float:
    if raw not in KNEE_BRANCHES:
        raise CpgConfigError("leg geometry knee_points", raw, f"one of {list(KNEE_BRANCHES)}")
    return KNEE_BRANCHES[raw]


def forward_kinematics(geom: "Leg", angles: np.ndarray, frame: str = "body") -> np.ndarray:
    """Foot-ball centre for joint angles ``(..., 3)`` [j1, j2, j3] rad -> positions ``(..., 3)`` metres.

    ``frame`` is ``"body"`` (trunk frame) or ``"leg"`` (the leg frame of the module docstring; for an
    abduction-first leg: body axes from its abduction axis).
    """
    q = np.asarray(angles, dtype=float)
    if q.shape[-1:] != (3,):
        raise CpgConfigError("joint angles shape", q.shape, "(..., 3): j1, j2, j3 in radians")
    if isinstance(geom, AbductionFirstLeg):
        return _from_hip(geom, geom.forward(q), frame)
    phi = q[..., 2] + geom.shank_angle
    # Foot in the thigh frame (after J1 and J2): knee offset plus the shank, which turns about y.
    a = geom.thigh_fore_aft + geom.shank_length * np.sin(phi)
    c = -geom.thigh_length - geom.shank_length * np.cos(phi)
    return _thigh_to_frame(geom, q, a, np.full_like(a, geom.thigh_outward), c, frame)


def _thigh_to_frame(geom: LegGeometry, q: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray,
                    frame: str) -> np.ndarray:
    """A point (a, b, c) of the thigh frame, through J2 then J1, into the leg or body frame."""
    q1, q2 = q[..., 0], q[..., 1]
    # J2 about x (positive: a downward vector moves outward), then J1 about y (positive: toward +x).
    y = b * np.cos(q2) - c * np.sin(q2)
    z2 = b * np.sin(q2) + c * np.cos(q2)
    x = a * np.cos(q1) - z2 * np.sin(q1)
    z = a * np.sin(q1) + z2 * np.cos(q1)
    p_leg = np.stack([x, y, z], axis=-1)
    if frame == "leg":
        return p_leg
    if frame == "body":
        return np.asarray(geom.hip) + geom.mirror * p_leg
    raise CpgConfigError("frame", frame, "'body' or 'leg'")


def knee_position(geom: "Leg", angles: np.ndarray, frame: str = "body") -> np.ndarray:
    """Knee axis point for joint angles ``(..., 3)`` rad -> ``(..., 3)`` metres (for drawing the leg)."""
    q = np.asarray(angles, dtype=float)
    if q.shape[-1:] != (3,):
        raise CpgConfigError("joint angles shape", q.shape, "(..., 3): j1, j2, j3 in radians")
    if isinstance(geom, AbductionFirstLeg):
        return _from_hip(geom, geom.knee(q), frame)
    shape = q.shape[:-1]
    return _thigh_to_frame(geom, q, np.full(shape, geom.thigh_fore_aft), np.full(shape, geom.thigh_outward),
                           np.full(shape, -geom.thigh_length), frame)


def _from_hip(geom: AbductionFirstLeg, p_hip: np.ndarray, frame: str) -> np.ndarray:
    if frame == "leg":
        return p_hip
    if frame == "body":
        return np.asarray(geom.hip) + p_hip
    raise CpgConfigError("frame", frame, "'body' or 'leg'")


def _describe(points: np.ndarray, bad: np.ndarray) -> str:
    idx = int(np.flatnonzero(bad.reshape(-1))[0])
    p = points.reshape(-1, 3)[idx]
    return f"sample {idx} at ({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}) m" + (
        f" ({int(bad.sum())} samples in all)" if bad.sum() > 1 else "")


def inverse_kinematics(geom: "Leg", positions: np.ndarray, frame: str = "body",
                       check_limits: bool = True) -> np.ndarray:
    """Joint angles ``(..., 3)`` rad that put the foot-ball centre at ``positions`` ``(..., 3)`` metres.

    Closed form: the hip-to-foot distance fixes the knee, the lateral coordinate then fixes J2, and the angle in
    the sagittal plane fixes J1. Raises `UnreachableTargetError` if any point is outside the reach annulus, too far
    sideways for the abductor, or (with ``check_limits``) needs a joint beyond the profile's limits.
    """
    p_in = np.asarray(positions, dtype=float)
    if p_in.shape[-1:] != (3,):
        raise CpgConfigError("foot positions shape", p_in.shape, "(..., 3) metres")
    if not np.all(np.isfinite(p_in)):
        raise CpgConfigError("foot positions", "non-finite values", "finite coordinates in metres")
    if frame == "body":
        p = (p_in - np.asarray(geom.hip)) * geom.mirror
    elif frame == "leg":
        p = p_in
    else:
        raise CpgConfigError("frame", frame, "'body' or 'leg'")
    q, cos_arg, ratio = geom.solve(p)
    bad = np.abs(cos_arg) > 1 + _REACH_EPS
    if np.any(bad):
        lo, hi = geom.reach()
        raise UnreachableTargetError(
            f"{geom.leg} foot position", _describe(p_in, bad),
            f"a hip-to-foot distance in [{lo:.4f}, {hi:.4f}] m")
    bad = np.abs(ratio) > 1 + _REACH_EPS
    if np.any(bad):
        raise UnreachableTargetError(
            f"{geom.leg} foot position", _describe(p_in, bad), geom.lateral_reach)

    if check_limits:
        lower, upper = np.asarray(geom.lower), np.asarray(geom.upper)
        out = np.any((q < lower - 1e-12) | (q > upper + 1e-12), axis=-1)
        if np.any(out):
            k = int(np.flatnonzero(out.reshape(-1))[0])
            qk = np.degrees(q.reshape(-1, 3)[k])
            limits = ", ".join(f"j{i + 1} [{math.degrees(lo):.1f}, {math.degrees(hi):.1f}]"
                               for i, (lo, hi) in enumerate(zip(geom.lower, geom.upper)))
            raise UnreachableTargetError(
                f"{geom.leg} foot position", _describe(p_in, out) +
                f" needing j1 {qk[0]:.1f}, j2 {qk[1]:.1f}, j3 {qk[2]:.1f} deg",
                f"a point reachable within the joint limits (deg): {limits}")
    return q


def _solve(p: np.ndarray, d_f: Any, d_o: Any, l1: Any, l2: Any, shank_angle: Any
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles for leg-frame points ``p`` (..., 3), the lengths broadcasting against p[..., 0].

    Returns (q, knee cosine argument, abductor ratio): an argument beyond +-1 means out of reach, and q is then
    the pose that gets closest along that degree of freedom (the leg stretched or folded, J2 at its reach).
    """
    px, py, pz = p[..., 0], p[..., 1], p[..., 2]
    # Knee: |p|^2 = d_f^2 + d_o^2 + l1^2 + l2^2 + 2 l2 (d_f sin(phi) + l1 cos(phi)), phi = q3 + shank_angle.
    rho = np.hypot(d_f, l1)
    alpha = np.arctan2(d_f, l1)
    cos_arg = (np.sum(p * p, axis=-1) - d_f ** 2 - d_o ** 2 - l1 ** 2 - l2 ** 2) / (2 * l2 * rho)
    phi = alpha + np.arccos(np.clip(cos_arg, -1.0, 1.0))
    q3 = phi - shank_angle
    # Abductor: p_y = d_o cos(q2) + c' sin(q2), c' = l1 + l2 cos(phi) the knee-to-foot drop in the thigh frame.
    a = d_f + l2 * np.sin(phi)
    c_down = l1 + l2 * np.cos(phi)
    ratio = py / np.hypot(d_o, c_down)
    q2 = np.arctan2(c_down, d_o) - np.arccos(np.clip(ratio, -1.0, 1.0))
    # Rotator: (a, z2) turned by q1 is (p_x, p_z).
    z2 = d_o * np.sin(q2) - c_down * np.cos(q2)
    q1 = np.arctan2(pz, px) - np.arctan2(z2, a)
    q1 = (q1 + np.pi) % (TWO_PI) - np.pi
    return np.stack([q1, q2, q3], axis=-1), cos_arg, ratio


class LegChains:
    """All legs of a robot as arrays (in the order given), to solve every foot at once on each control tick.

    `inverse` never raises: a point out of reach gives the closest pose along each degree of freedom and is
    flagged, so a controller can saturate and report instead of stopping. The legs share one chain kind.
    """

    def __init__(self, geometries: "list[Leg] | tuple[Leg, ...]") -> None:
        g = list(geometries)
        self._abduction_first = isinstance(g[0], AbductionFirstLeg)
        if any(isinstance(x, AbductionFirstLeg) != self._abduction_first for x in g):
            raise CpgConfigError("leg chains", [type(x).__name__ for x in g], "legs of one chain kind")
        self.hip = np.array([x.hip for x in g], dtype=float)
        self.mirror = np.array([x.mirror for x in g])
        self._lengths: tuple[np.ndarray, ...]
        if self._abduction_first:
            a = cast(list[AbductionFirstLeg], g)
            self._lengths = (np.array([x.offset for x in a]), np.array([x.thigh_length for x in a]),
                             np.array([x.shank_length for x in a]), np.array([x.sense for x in a]),
                             np.array([x.knee_sign for x in a]))
        else:
            p = cast(list[LegGeometry], g)
            self._lengths = tuple(np.array([getattr(x, k) for x in p], dtype=float) for k in
                                  ("thigh_fore_aft", "thigh_outward", "thigh_length", "shank_length", "shank_angle"))

    def inverse(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Body-frame foot positions (legs, 3) m -> (joint angles (legs, 3) rad, out of reach (legs,) bool)."""
        solver = _solve_abduction_first if self._abduction_first else _solve
        q, cos_arg, ratio = solver((positions - self.hip) * self.mirror, *self._lengths)
        return q, (np.abs(cos_arg) > 1 + _REACH_EPS) | (np.abs(ratio) > 1 + _REACH_EPS)


Leg = Union[LegGeometry, AbductionFirstLeg]   # one leg of either chain
