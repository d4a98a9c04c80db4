"""PyBullet simulation of the AIBO ERS-7: the robot on a flat floor, position servos with the ERS-7's speed limits.

No ROS here: sim_node (ROS) and the gait runner (no ROS) both drive this class.

    sim = AiboSim(profile="aibo_ers7", config="sim_physics.yaml", gui=False)
    sim.reset()
    sim.set_targets(q)           # (12,) rad in profile order
    sim.step(5)                  # 5 physics steps
    pos, vel, eff = sim.joint_states()
"""
from __future__ import annotations

import contextlib
import math
import os
import sys
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pybullet as pb

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError, finite
from cpg_core.profile import RobotProfile, load_robot_profile

from .disturbances import Terrain, TrunkPush, build_ground, terrain_from_dict
from .robot_model import sim_model, with_overrides

# physics.constraint_solver values: PyBullet's iterative sequential-impulse solver, or a direct (Dantzig) solve of
# the mixed LCP, which for this small robot is exact and cheaper than 30 SI iterations.
CONSTRAINT_SOLVERS = {"sequential_impulse": pb.CONSTRAINT_SOLVER_LCP_SI, "dantzig": pb.CONSTRAINT_SOLVER_LCP_DANTZIG}


@contextlib.contextmanager
def _quiet_stdout():
    """Silence C-level prints on fd 1 (PyBullet announces a solver switch there; our stdout may carry JSON)."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def urdf_dirs() -> list[Path]:
    """Where the robot URDF is looked for: the install tree's share/sim_bridge/urdf, AMENT_PREFIX_PATH, the source."""
    here = Path(__file__).resolve().parent
    dirs = []
    if len(here.parents) > 3:  # <prefix>/lib/pythonX.Y/site-packages/sim_bridge -> <prefix>/share/sim_bridge/urdf
        dirs.append(here.parents[3] / "share" / "sim_bridge" / "urdf")
    for prefix in filter(None, os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)):
        dirs.append(Path(prefix) / "share" / "sim_bridge" / "urdf")
    dirs.append(here.parent / "urdf")  # source checkout: src/sim_bridge/urdf
    return dirs


def find_urdf(name: str = "aibo_ers7.urdf") -> Path:
    """Resolve a URDF file name (see `urdf_dirs`) or an existing path."""
    path = Path(name)
    if path.is_file():
        return path
    for d in urdf_dirs():
        if (d / name).is_file():
            return d / name
    raise CpgConfigError("urdf", name, f"an existing file, or a file name found in: {[str(d) for d in urdf_dirs()]}")


def _positive(section: dict[str, Any], key: str, where: str) -> float:
    return finite(f"{where}.{key}", section.get(key), 0.0, allowed="a positive finite number", lo_open=True)


class AiboSim:
    """The simulated robot. Joint arrays are always (12,) in the profile's order (`joint_names`).

    Parameters
    ----------
    profile: robot profile name or path (joint names, limits, speed limits).
    config: physics/servo config file (see config/sim_physics.yaml).
    gui: open the PyBullet GUI instead of running headless (DIRECT).
    urdf: URDF file name or path; default ``<profile name>.urdf`` from share/sim_bridge/urdf.
    friction: override of the feet's lateral friction coefficient (physics.foot_friction).
    torque_limit_nm: override of the servo torque limit (servo.torque_limit_nm).
    mass_scale: every link's mass and inertia times this (1.0 = the URDF), e.g. 0.9 / 1.1 for a +-10 % robot.
    terrain: the ground (sim_bridge.disturbances.Terrain); default the config's ``terrain`` section.
    """

    def __init__(self, profile: RobotProfile | str = "aibo_ers7", config: str = "sim_physics.yaml",
                 gui: bool = False, urdf: str | None = None, friction: float | None = None,
                 torque_limit_nm: float | None = None, mass_scale: float = 1.0,
                 terrain: Terrain | None = None) -> None:
        self.profile = load_robot_profile(profile) if not isinstance(profile, RobotProfile) else profile
        self.model = sim_model(self.profile)   # URDF, feet and physics overrides from the profile
        cfg = with_overrides(load_yaml(config), self.model.physics, config)
        phys, servo, reset, fall = cfg["physics"], cfg["servo"], cfg["reset"], cfg["fall"]
        self.dt = _positive(phys, "timestep_s", "physics")
        self.friction = finite("friction", phys["foot_friction"] if friction is None else friction, 0.0,
                               allowed="a finite friction coefficient >= 0")
        self.torque_limit_nm = (_positive(servo, "torque_limit_nm", "servo") if torque_limit_nm is None
                                else finite("torque_limit_nm", torque_limit_nm, 0.0, allowed="a positive torque in N m",
                                            lo_open=True))
        self.mass_scale = finite("mass_scale", mass_scale, 0.1, 10.0,
                                 "a finite factor within [0.1, 10] (1.0 = the URDF's masses)")
        self._bandwidth = _positive(servo, "bandwidth_per_s", "servo")
        self._joint_damping = float(servo.get("joint_damping", 0.0))
        self._contact_threshold = float(phys.get("contact_threshold_n", 0.0))
        self._phys = phys
        self._reset_cfg = reset
        # the ground (sim_bridge.disturbances): the argument, else the config's `terrain` section (flat without)
        self.terrain = terrain if terrain is not None else terrain_from_dict(cfg.get("terrain"))
        self._push: TrunkPush | None = None
        self.max_tilt_rad = _positive(fall, "max_tilt_rad", "fall")
        self.min_height_fraction = _positive(fall, "min_height_fraction", "fall")

        self.joint_names: tuple[str, ...] = self.profile.joint_names
        self.lower, self.upper = self.profile.lower, self.profile.upper
        self.max_velocity = self.profile.max_velocity
        self.client_id: int = pb.connect(pb.GUI if gui else pb.DIRECT)  # PyBullet client of this simulation
        if self.client_id < 0:
            raise RuntimeError("PyBullet could not connect (GUI needs a display)")
        self._urdf_path = find_urdf(urdf or self.model.urdf)
        # Per joint: the profile's max_effort, unless a torque limit is given (then every joint has it).
        self._joint_torque = [self.torque_limit_nm if torque_limit_nm is not None or j.max_effort is None
                              else j.max_effort for j in self.profile.joints]
        self._build_world()
        self.sim_time = 0.0
        self.nominal_height = float("nan")
        self._targets = self.stand_pose()

    # ----------------------------------------------------------------- world
    def _build_world(self) -> None:
        c, phys = self.client_id, self._phys
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0, 0, -float(phys["gravity"]), physicsClientId=c)
        solver = phys.get("constraint_solver", "sequential_impulse")
        if solver not in CONSTRAINT_SOLVERS:
            raise CpgConfigError("physics.constraint_solver", solver, f"one of {sorted(CONSTRAINT_SOLVERS)}")
        with _quiet_stdout():
            pb.setPhysicsEngineParameter(fixedTimeStep=self.dt, numSolverIterations=int(phys["solver_iterations"]),
                                         numSubSteps=0, constraintSolverType=CONSTRAINT_SOLVERS[solver],
                                         physicsClientId=c)
        self.plane = build_ground(self.terrain, c)
        pb.changeDynamics(self.plane, -1, lateralFriction=float(phys["ground_friction"]),
                          restitution=float(phys.get("restitution", 0.0)), physicsClientId=c)
        self.robot = pb.loadURDF(str(self._urdf_path), [0, 0, 0.3],
                                 flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        by_name = {}
        for j in range(pb.getNumJoints(self.robot, physicsClientId=c)):
            info = pb.getJointInfo(self.robot, j, physicsClientId=c)
            by_name[info[1].decode()] = j
        missing = [n for n in self.joint_names if n not in by_name]
        if missing:
            raise CpgConfigError("urdf joints", missing, f"joints named as in the profile (URDF {self._urdf_path})")
        self._jidx = [by_name[n] for n in self.joint_names]
        n = len(self._jidx)
        self._zeros, self._ones = [0.0] * n, [1.0] * n
        self._gains, self._forces = [self._bandwidth * self.dt] * n, list(self._joint_torque)
        for j, vmax in zip(self._jidx, self.max_velocity):  # the servo speed limits, once (see set_targets)
            pb.setJointMotorControl2(self.robot, j, pb.POSITION_CONTROL, targetPosition=0.0, force=0.0,
                                     maxVelocity=float(vmax), physicsClientId=c)
        self._foot_links = [self._foot_link(by_name, leg) for leg in self.profile.legs]   # foot_contacts order
        self._foot_slot = {link: k for k, link in enumerate(self._foot_links)}
        # The foot-ball centre in its link's inertial frame (the collision shape's local frame).
        self._foot_local = [pb.getCollisionShapeData(self.robot, link, physicsClientId=c)[0][5:7]
                            for link in self._foot_links]
        self._foot_radius = float(pb.getCollisionShapeData(self.robot, self._foot_links[0], physicsClientId=c)[0][3][0])
        if self.mass_scale != 1.0:   # a uniformly heavier/lighter robot: same shape, same mass distribution
            for link in range(-1, pb.getNumJoints(self.robot, physicsClientId=c)):
                info = pb.getDynamicsInfo(self.robot, link, physicsClientId=c)
                pb.changeDynamics(self.robot, link, mass=info[0] * self.mass_scale,
                                  localInertiaDiagonal=[i * self.mass_scale for i in info[2]], physicsClientId=c)
        self.total_mass = sum(pb.getDynamicsInfo(self.robot, j, physicsClientId=c)[0]
                              for j in range(-1, pb.getNumJoints(self.robot, physicsClientId=c)))
        inertial = pb.getDynamicsInfo(self.robot, -1, physicsClientId=c)
        # PyBullet's base frame is the trunk's principal inertia frame (offset and, with the head's mass, tilted).
        self._base_inertial = (inertial[3], inertial[4])
        self._base_inertial_inv = pb.invertTransform(inertial[3], inertial[4])
        for link in self._foot_links:
            pb.changeDynamics(self.robot, link, lateralFriction=self.friction,
                              spinningFriction=float(phys.get("foot_spinning_friction", 0.0)),
                              rollingFriction=float(phys.get("foot_rolling_friction", 0.0)),
                              restitution=float(phys.get("restitution", 0.0)), physicsClientId=c)
        for j in self._jidx:
            pb.changeDynamics(self.robot, j, jointDamping=self._joint_damping, physicsClientId=c)

    def _foot_link(self, by_name: dict[str, int], leg: str) -> int:
        """The link holding a leg's foot ball: the profile's foot link, a separate ``<leg>_foot`` link, or
        (generated URDF) the shank. A link's index is that of the joint whose child it is."""
        c = self.client_id
        if self.model.foot_links is not None:
            by_child = {pb.getJointInfo(self.robot, j, physicsClientId=c)[12].decode(): j for j in by_name.values()}
            if self.model.foot_links[leg] not in by_child:
                raise CpgConfigError(f"profile simulation.foot_links.{leg}", self.model.foot_links[leg],
                                     f"a link of {self._urdf_path}: {sorted(by_child)}")
            link = by_child[self.model.foot_links[leg]]
        else:
            link = by_name.get(f"{leg.lower()}_foot_fixed", by_name[self.profile.joint(leg, "j3").name])
        shapes = pb.getCollisionShapeData(self.robot, link, physicsClientId=c)
        if len(shapes) != 1 or shapes[0][2] != pb.GEOM_SPHERE:
            raise CpgConfigError(f"urdf foot of {leg}", [s[2] for s in shapes],
                                 f"exactly one sphere collision shape (URDF {self._urdf_path})")
        return link

    def stand_pose(self) -> np.ndarray:
        """The start pose from the config (reset.stand_pose_deg), (12,) rad."""
        pose = self._reset_cfg["stand_pose_deg"]
        q = np.empty(len(self.joint_names))
        for k, j in enumerate(self.profile.joints):
            q[k] = np.radians(float(pose["front" if self.profile.is_front(j.leg) else "hind"][j.role]))
        return np.clip(q, self.lower, self.upper)

    def reset(self, positions: Sequence[float] | np.ndarray | None = None, seed: int | None = None) -> None:
        """Put the robot in a start pose (default: `stand_pose`), feet just above the floor, and let it settle.

        The clock restarts at 0 after settling; `nominal_height` is the settled trunk height.
        With a seed, small uniform noise (reset.noise_rad) is added to the start angles.
        """
        c = self.client_id
        q0 = self.stand_pose() if positions is None else self._validated(positions)
        if seed is not None:
            noise = float(self._reset_cfg.get("noise_rad", 0.0))
            q0 = q0 + np.random.default_rng(seed).uniform(-noise, noise, q0.shape)
        q0 = np.clip(q0, self.lower, self.upper)
        self._push = None   # a push in progress ends with the reset
        self.set_base_pose([0, 0, 0.3], [0, 0, 0, 1])
        pb.resetBaseVelocity(self.robot, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        for j, q in zip(self._jidx, q0):
            pb.resetJointState(self.robot, j, float(q), 0.0, physicsClientId=c)
        # Lower the robot until the lowest foot ball is drop_clearance_m above the floor.
        feet = self.foot_positions()
        lowest = min(f[2] - self.terrain.height_at(f[0], f[1]) for f in feet) - self._foot_radius
        pos, orn = pb.getBasePositionAndOrientation(self.robot, physicsClientId=c)
        drop = float(self._reset_cfg.get("drop_clearance_m", 0.0))
        pb.resetBasePositionAndOrientation(self.robot, [pos[0], pos[1], pos[2] - lowest + drop], orn,
                                           physicsClientId=c)
        self.set_targets(q0)
        self.step(int(round(float(self._reset_cfg.get("settle_s", 0.0)) / self.dt)))
        self.sim_time = 0.0
        self.nominal_height = float(self.base_pose()[0][2])

    # ------------------------------------------------------------- commands
    def _validated(self, positions: Sequence[float] | np.ndarray) -> np.ndarray:
        q = np.asarray(positions, dtype=float)
        if q.shape != (len(self.joint_names),):
            raise CpgConfigError("joint targets", f"shape {q.shape}", f"({len(self.joint_names)},) in profile order")
        if not np.all(np.isfinite(q)):
            bad = [n for n, v in zip(self.joint_names, q) if not np.isfinite(v)]
            raise CpgConfigError("joint targets", f"non-finite values for {bad}", "finite angles in rad")
        return q

    def set_targets(self, positions: Sequence[float] | np.ndarray) -> int:
        """Command joint positions (rad, profile order). Clamps to the joint limits; returns how many were clamped.

        Raises CpgConfigError (and keeps the old targets) on a wrong shape or non-finite values.
        """
        q = self._validated(positions)
        clamped_q = np.clip(q, self.lower, self.upper)
        clamped = int(np.count_nonzero(clamped_q != q))
        self.apply_targets(clamped_q)
        return clamped

    def apply_targets(self, positions: np.ndarray) -> None:
        """`set_targets` without its checks, for a caller whose targets are finite and within the profile's limits
        by construction (the runner replaying LocomotionController output, which clamps to the same limits)."""
        self._targets = positions
        # One call for the 12 motors (PyBullet's position gain: v = gain * error / dt, capped at maxVelocity).
        # The speed limits (maxVelocity) stay from _build_world: the array call cannot set them and leaves them be.
        pb.setJointMotorControlArray(self.robot, self._jidx, pb.POSITION_CONTROL, targetPositions=positions.tolist(),
                                     targetVelocities=self._zeros, positionGains=self._gains,
                                     velocityGains=self._ones, forces=self._forces, physicsClientId=self.client_id)

    @property
    def targets(self) -> np.ndarray:
        """The joint targets in force (after clamping)."""
        return self._targets.copy()

    def step(self, n: int = 1) -> None:
        """Advance the physics by n steps of `dt`."""
        for _ in range(int(n)):
            if self._push is not None and not self._push.apply(self.robot, self.client_id, self.dt):
                self._push = None
            pb.stepSimulation(physicsClientId=self.client_id)
        self.sim_time += int(n) * self.dt

    def push(self, force: Sequence[float], duration_s: float, torque: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
        """Push the trunk with ``force`` (N) and ``torque`` (N m), trunk frame, for ``duration_s`` of simulated
        time from the next step on (replaces a push in progress; sim_bridge.disturbances.TrunkPush)."""
        self._push = TrunkPush.checked(force, torque, duration_s)

    # ------------------------------------------------------------- sensors
    def joint_states(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint positions (rad), velocities (rad/s) and applied motor torques (N m), profile order."""
        states = pb.getJointStates(self.robot, self._jidx, physicsClientId=self.client_id)
        pos = np.fromiter((s[0] for s in states), float, len(states))
        vel = np.fromiter((s[1] for s in states), float, len(states))
        eff = np.fromiter((s[3] for s in states), float, len(states))
        return pos, vel, eff

    def joint_power(self) -> float:
        """Mechanical power of the motors, sum |torque x joint velocity| (W), without building arrays."""
        return sum(abs(s[1] * s[3]) for s in pb.getJointStates(self.robot, self._jidx, physicsClientId=self.client_id))

    def base_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Trunk frame (origin level with the J1 axes) in the world: position (m), quaternion (x, y, z, w)."""
        com_pos, com_orn = pb.getBasePositionAndOrientation(self.robot, physicsClientId=self.client_id)
        pos, orn = pb.multiplyTransforms(com_pos, com_orn, *self._base_inertial_inv)
        return np.array(pos), np.array(orn)

    def set_base_pose(self, position: Sequence[float], orientation: Sequence[float] = (0, 0, 0, 1)) -> None:
        """Teleport the trunk frame (see `base_pose`) to position (m) and quaternion (x, y, z, w); joints unchanged."""
        pos, orn = pb.multiplyTransforms(position, orientation, *self._base_inertial)
        pb.resetBasePositionAndOrientation(self.robot, pos, orn, physicsClientId=self.client_id)

    def base_velocity(self) -> tuple[np.ndarray, np.ndarray]:
        """Trunk centre-of-mass velocity in the world frame: linear (m/s), angular (rad/s)."""
        v, w = pb.getBaseVelocity(self.robot, physicsClientId=self.client_id)
        return np.array(v), np.array(w)

    def foot_contacts(self) -> tuple[np.ndarray, np.ndarray]:
        """Feet touching the floor (bool) and their total normal force (N), in the profile's leg order."""
        force = np.zeros(4)
        for cp in pb.getContactPoints(self.robot, self.plane, physicsClientId=self.client_id):
            slot = self._foot_slot.get(cp[3])
            if slot is not None:
                force[slot] += cp[9]
        return force > self._contact_threshold, force

    def foot_positions(self) -> np.ndarray:
        """World positions of the foot-ball centres (legs, 3), in the profile's leg order."""
        c = self.client_id
        states = pb.getLinkStates(self.robot, self._foot_links, computeForwardKinematics=True, physicsClientId=c)
        return np.array([pb.multiplyTransforms(s[0], s[1], *local)[0]
                         for s, local in zip(states, self._foot_local)])

    def roll_pitch_yaw(self) -> np.ndarray:
        """Trunk orientation as roll, pitch, yaw (rad)."""
        return np.array(pb.getEulerFromQuaternion(self.base_pose()[1]))

    def fallen(self, pose: tuple[np.ndarray, np.ndarray] | None = None) -> bool:
        """True if |roll| or |pitch| exceeds fall.max_tilt_rad or the trunk is below min_height_fraction of nominal.

        ``pose``: a `base_pose` result the caller already has (saves a query), else the current pose.
        """
        pos, orn = self.base_pose() if pose is None else pose
        x, y, z, w = (float(v) for v in orn)   # roll and pitch as pb.getEulerFromQuaternion (ZYX), in plain floats
        roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
        pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - z * x))))
        height = pos[2] - self.terrain.height_at(pos[0], pos[1])   # above the ground under the trunk
        low = math.isfinite(self.nominal_height) and height < self.min_height_fraction * self.nominal_height
        return bool(abs(roll) > self.max_tilt_rad or abs(pitch) > self.max_tilt_rad or low)

    def close(self) -> None:
        """Disconnect from PyBullet (idempotent)."""
        if self.client_id is not None and self.client_id >= 0:
            try:
                pb.disconnect(physicsClientId=self.client_id)
            except pb.error:
                pass
            self.client_id = -1

    def __enter__(self) -> "AiboSim":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
