"""Sensory feedback in the sans-ROS runner: the simulator's foot forces and trunk attitude into cpg_core.feedback.

    from sim_bridge.runner import run_gait
    from sim_bridge.feedback_loop import Push
    m = run_gait("trot", 10.0, feedback="feedback.yaml", pushes=[Push(5.0, (0.0, 8.0, 0.0))])

What the runner feeds is what the bridges publish: the feet's normal forces (sim_node's foot_contacts effort) and
the trunk's roll, pitch and body-frame angular velocity (sim_node's imu, without its noise).
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from cpg_core.controller import LocomotionController
from cpg_core.feedback import FeedbackConfig

from .physics import AiboSim


@dataclass(frozen=True)
class Push:
    """A push on the trunk at simulated time ``at_s``: force (N) in the trunk frame for ``duration_s``."""
    at_s: float
    force: tuple[float, float, float]
    duration_s: float = 0.1


class FeedbackSession:
    """Feeds the controller's sensory feedback once per control tick from the simulator."""

    def __init__(self, ctrl: LocomotionController, config: FeedbackConfig | str | os.PathLike) -> None:
        self.feedback = ctrl.enable_feedback(config)

    def tick(self, sim: AiboSim, forces: np.ndarray) -> None:
        self.feedback.set_loads(forces)
        roll, pitch, _ = sim.roll_pitch_yaw()
        _, omega_world = sim.base_velocity()
        _, orn = sim.base_pose()
        rot = np.array(pb.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
        omega = rot.T @ omega_world                 # body frame, as an imu reports it
        self.feedback.set_attitude(float(roll), float(pitch), float(omega[0]), float(omega[1]))


class PushSchedule:
    """The runner's pushes, started when the simulated time reaches each one's ``at_s``."""

    def __init__(self, pushes: list[Push] | tuple[Push, ...]) -> None:
        self.pending = sorted(pushes, key=lambda p: p.at_s)

    def tick(self, sim: AiboSim) -> None:
        while self.pending and sim.sim_time + 1e-9 >= self.pending[0].at_s:
            p = self.pending.pop(0)
            sim.push(p.force, p.duration_s)
