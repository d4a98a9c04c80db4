"""Leg kinematics of a chain whose first joint is the hip abduction (Unitree A1, MIT Mini Cheetah, most modern
quadrupeds): trunk -abduction (body x)-> hip -thigh (y)-> thigh -knee (y)-> shank -> foot.

The ERS-7's chain turns its thigh first and abducts after it (cpg_core.kinematics); a geometry file says which
chain a robot has (``chain: abduction_first``). Here the angles are first solved in one standard sense for every
leg, then turned into the URDF's own angles by the file's ``joint_sense`` (URDF angle = sense x standard angle):

* abduction a about body +x: positive moves a foot towards +y (a left foot outward, a right one inward);
* thigh t about +y: positive swings the leg backward;
* knee k about +y, relative to the thigh: ``knee_points: backward`` takes the branch k < 0 (the knee behind
  the hip-to-foot line, foot ahead of the knee), ``forward`` the branch k > 0.

With every angle 0 the leg hangs straight down from the thigh axis, which sits ``abduction_offset_m`` outward of
the abduction axis. Foot relative to the abduction axis, in body axes, with u = (-l1 sin t - l2 sin(t + k),
-l1 cos t - l2 cos(t + k)) the foot in the leg's plane and d the signed offset (+ left, - right):
``p = (u_x, d cos a - u_z sin a, d sin a + u_z cos a)``. Lengths metres, angles radians.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

KNEE_BRANCHES = {"backward": -1.0, "forward": 1.0}


@dataclass(frozen=True)
class AbductionFirstLeg:
    """One leg of an abduction-first chain (see the module docstring)."""
    leg: str
    hip: tuple[float, float, float]     # abduction axis in the body frame
    abduction_offset: float             # abduction axis to thigh axis, outward (metres, >= 0)
    thigh_length: float
    shank_length: float                 # knee to foot centre
    sense: tuple[float, float, float]   # URDF angle = sense x standard angle, for j1 (thigh), j2 (abduction), j3
    knee_sign: float                    # -1: the knee points backward, +1: forward
    lower: tuple[float, float, float]   # joint limits j1, j2, j3 (rad, URDF angles), from the robot profile
    upper: tuple[float, float, float]
    is_front: bool
    is_left: bool

    # what `cpg_core.kinematics.inverse_kinematics` says of a point too close to the abduction axis
    lateral_reach = "a point at least the thigh's offset from the abduction axis (y-z plane)"

    @property
    def mirror(self) -> np.ndarray:
        """Body axes are this chain's leg axes (the solver works in them for every leg)."""
        return np.ones(3)

    @property
    def offset(self) -> float:
        """The thigh axis' signed lateral offset (+ on a left leg)."""
        return self.abduction_offset if self.is_left else -self.abduction_offset

    def reach(self) -> tuple[float, float]:
        """Smallest and largest thigh-axis-to-foot distance in the leg's plane (metres, limits ignored)."""
        return abs(self.thigh_length - self.shank_length), self.thigh_length + self.shank_length

    def forward(self, angles: np.ndarray) -> np.ndarray:
        """Foot centre relative to the abduction axis, body axes, for URDF angles ``(..., 3)`` [j1, j2, j3]."""
        q = np.asarray(angles, dtype=float) * np.asarray(self.sense)
        t, a, k = q[..., 0], q[..., 1], q[..., 2]
        ux = -self.thigh_length * np.sin(t) - self.shank_length * np.sin(t + k)
        uz = -self.thigh_length * np.cos(t) - self.shank_length * np.cos(t + k)
        d = self.offset
        return np.stack([ux, d * np.cos(a) - uz * np.sin(a), d * np.sin(a) + uz * np.cos(a)], axis=-1)

    def knee(self, angles: np.ndarray) -> np.ndarray:
        """Knee axis point relative to the abduction axis, body axes (for drawing the leg)."""
        q = np.asarray(angles, dtype=float) * np.asarray(self.sense)
        t, a = q[..., 0], q[..., 1]
        kx, kz = -self.thigh_length * np.sin(t), -self.thigh_length * np.cos(t)
        d = self.offset
        return np.stack([kx, d * np.cos(a) - kz * np.sin(a), d * np.sin(a) + kz * np.cos(a)], axis=-1)

    def solve(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """URDF angles for foot points ``p`` (..., 3) relative to the abduction axis; see `solve`."""
        return solve(p, self.offset, self.thigh_length, self.shank_length, np.asarray(self.sense), self.knee_sign)


def solve(p: np.ndarray, offset: Any, l1: Any, l2: Any, sense: Any, knee_sign: Any
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles (..., 3) [j1, j2, j3] (URDF senses) for points ``p`` (..., 3) relative to the abduction axes;
    the per-leg values broadcast against p[..., 0] (``sense`` against p).

    Returns (q, knee cosine argument, lateral ratio |offset| / |p_yz|): an argument beyond +-1 or a ratio above 1
    is out of reach, and q is then the closest pose along that degree of freedom (leg stretched or folded, the
    foot straight under the thigh axis).
    """
    px, py, pz = p[..., 0], p[..., 1], p[..., 2]
    yz2 = py * py + pz * pz
    ratio = np.abs(offset) / np.sqrt(np.maximum(yz2, 1e-300))
    uz = -np.sqrt(np.maximum(yz2 - offset * offset, 0.0))          # the foot in the leg's plane, below the hip
    cos_arg = (px * px + uz * uz - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    k = knee_sign * np.arccos(np.clip(cos_arg, -1.0, 1.0))
    a = np.arctan2(pz, py) - np.arctan2(uz, offset)
    a = (a + np.pi) % (2.0 * np.pi) - np.pi
    t = np.arctan2(-px, -uz) - np.arctan2(l2 * np.sin(k), l1 + l2 * np.cos(k))
    t = (t + np.pi) % (2.0 * np.pi) - np.pi
    return np.stack([t, a, k], axis=-1) * sense, cos_arg, ratio
