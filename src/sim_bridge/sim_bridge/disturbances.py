"""Test conditions of the simulated robot: the ground (flat, rough heightfield, slope) and pushes on the trunk.

    terrain = terrain_from_dict({"kind": "rough", "height_m": 0.01, "seed": 3})
    sim = AiboSim(terrain=terrain)
    sim.push(force=[0, 5.0, 0], duration_s=0.1)      # 0.5 N s to the left (trunk frame), from the next step on

Settings (defaults) in config/sim_physics.yaml, section ``terrain``; sim_node's ``terrain*`` parameters and the
runner's ``terrain=`` take the same fields. A rough ground is a PyBullet heightfield with heights uniform in
[-height_m, +height_m] per cell, reproducible from its seed; a slope is a plane tilted about the world y axis
(positive: uphill along +x, the robot's start heading).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np
import pybullet as pb

from cpg_core.errors import CpgConfigError, finite, integer

TERRAIN_KINDS = ("flat", "rough", "slope")


@dataclass(frozen=True)
class Terrain:
    kind: str = "flat"
    height_m: float = 0.01          # rough: heights uniform in [-height_m, +height_m]
    cell_m: float = 0.04            # rough: heightfield grid spacing
    length_m: float = 26.0          # rough: extent along x (the robot walks +x), from x = -2 m
    width_m: float = 14.0           # rough: extent along y, centred
    seed: int = 0                   # rough: heights' random seed
    slope_deg: float = 0.0          # slope: incline about y, + = uphill along +x

    def height_at(self, x: float, y: float) -> float:
        """Ground height (m) under a point: exact on flat and slope, the nearest cell's on rough (within the
        cell size's slope of the true surface)."""
        if self.kind == "slope":
            return x * math.tan(math.radians(self.slope_deg))
        if self.kind == "rough":
            heights = _heights(self)
            rows, cols = heights.shape
            i = int(round((y + self.width_m / 2) / self.cell_m))
            j = int(round((x + 2.0) / self.cell_m))          # the field spans x in [-2, length - 2]
            if 0 <= i < rows and 0 <= j < cols:
                return float(heights[i, j])
        return 0.0


_HEIGHTS: dict[Terrain, np.ndarray] = {}


def _heights(t: Terrain) -> np.ndarray:
    """The heightfield (rows along y, columns along x), drawn once per terrain."""
    if t not in _HEIGHTS:
        rows, cols = int(round(t.width_m / t.cell_m)) + 1, int(round(t.length_m / t.cell_m)) + 1
        h = np.random.default_rng(t.seed).uniform(-t.height_m, t.height_m, (rows, cols))
        h[0, 0], h[-1, -1] = -t.height_m, t.height_m   # PyBullet centres the field on (min + max) / 2: pin both
        _HEIGHTS.clear()
        _HEIGHTS[t] = h
    return _HEIGHTS[t]


def terrain_from_dict(data: Mapping[str, Any] | None, where: str = "terrain") -> Terrain:
    """Validate a terrain section (config/sim_physics.yaml ``terrain``, sim_node's parameters)."""
    data = dict(data or {})
    unknown = set(data) - set(Terrain.__dataclass_fields__)
    if unknown:
        raise CpgConfigError(f"{where} fields", sorted(unknown), f"fields among {list(Terrain.__dataclass_fields__)}")
    kind = data.get("kind", "flat")
    if kind not in TERRAIN_KINDS:
        raise CpgConfigError(f"{where}.kind", kind, f"one of {list(TERRAIN_KINDS)}")
    return Terrain(
        kind=kind,
        height_m=finite(f"{where}.height_m", data.get("height_m", 0.01), 0.0, 0.1, unit="m"),
        cell_m=finite(f"{where}.cell_m", data.get("cell_m", 0.04), 0.005, 1.0, unit="m"),
        length_m=finite(f"{where}.length_m", data.get("length_m", 26.0), 1.0, 200.0, unit="m"),
        width_m=finite(f"{where}.width_m", data.get("width_m", 14.0), 1.0, 200.0, unit="m"),
        seed=integer(f"{where}.seed", data.get("seed", 0), 0, 2**31 - 1),
        slope_deg=finite(f"{where}.slope_deg", data.get("slope_deg", 0.0), -30.0, 30.0, unit="deg"))


def terrain_from_parameters(params: Mapping[str, Any], config: Mapping[str, Any] | None) -> Terrain:
    """sim_node's terrain parameters over the physics config's ``terrain`` section."""
    data = dict((config or {}).get("terrain") or {})
    data.update(kind=params["terrain"], height_m=params["terrain_height_m"], seed=params["terrain_seed"],
                slope_deg=params["terrain_slope_deg"])
    return terrain_from_dict(data, "terrain parameters")


def build_ground(terrain: Terrain, client: int) -> int:
    """Create the ground body of ``terrain`` in a PyBullet client; returns its body id."""
    if terrain.kind == "rough":
        heights = _heights(terrain)
        rows, cols = heights.shape
        shape = pb.createCollisionShape(pb.GEOM_HEIGHTFIELD, meshScale=[terrain.cell_m, terrain.cell_m, 1.0],
                                        heightfieldData=heights.ravel().tolist(), numHeightfieldRows=cols,
                                        numHeightfieldColumns=rows, physicsClientId=client)
        # the field is centred on its base position: shift it so it spans x in [-2, length - 2]
        return pb.createMultiBody(0, shape, basePosition=[terrain.length_m / 2 - 2.0, 0, 0], physicsClientId=client)
    shape = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client)
    if terrain.kind == "slope":
        # uphill along +x: the plane's normal tilts back, a rotation of -slope about y
        orn = pb.getQuaternionFromEuler([0.0, -math.radians(terrain.slope_deg), 0.0])
        return pb.createMultiBody(0, shape, baseOrientation=orn, physicsClientId=client)
    return pb.createMultiBody(0, shape, physicsClientId=client)


@dataclass
class TrunkPush:
    """A force (and torque) on the trunk, in the trunk frame (x forward, y left, z up), at its centre of mass,
    applied every physics step for ``duration_s`` of simulated time."""
    force: np.ndarray
    torque: np.ndarray
    remaining_s: float

    @classmethod
    def checked(cls, force: Sequence[float], torque: Sequence[float] = (0.0, 0.0, 0.0),
                duration_s: float = 0.1) -> "TrunkPush":
        f, tq = np.asarray(force, dtype=float), np.asarray(torque, dtype=float)
        for name, v, unit in (("push force", f, "N"), ("push torque", tq, "N m")):
            if v.shape != (3,) or not np.all(np.isfinite(v)) or np.any(np.abs(v) > 1000.0):
                raise CpgConfigError(name, v.tolist(), f"3 finite components within +-1000 {unit} (trunk frame)")
        d = finite("push duration_s", duration_s, 0.0, 10.0, lo_open=True, unit="s")
        return cls(f, tq, d)

    def apply(self, robot: int, client: int, dt: float) -> bool:
        """Apply for one physics step; False once the push is over."""
        if self.remaining_s <= 1e-12:
            return False
        pos, orn = pb.getBasePositionAndOrientation(robot, physicsClientId=client)
        rot = np.array(pb.getMatrixFromQuaternion(orn, physicsClientId=client)).reshape(3, 3)
        pb.applyExternalForce(robot, -1, (rot @ self.force).tolist(), pos, pb.WORLD_FRAME, physicsClientId=client)
        if self.torque.any():
            pb.applyExternalTorque(robot, -1, (rot @ self.torque).tolist(), pb.WORLD_FRAME, physicsClientId=client)
        self.remaining_s -= dt
        return True
