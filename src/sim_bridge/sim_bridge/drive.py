"""Velocity commands for the sans-ROS runner: cpg_core.steering in the loop, the simulator's true yaw as feedback.

    from sim_bridge.runner import run_gait
    from sim_bridge.drive import Drive
    m = run_gait("walk", 20.0, drive=Drive(lambda t: (0.2, 0.0), closed_loop=True), record_series=True)
    m.series["drive"]["speed_cmd"]

The command is a function of simulated time -> (linear.x m/s, angular.z rad/s); `gait_at` (optional) switches
gaits by time, or `auto_gait` lets the speed pick them (cpg_core.auto_gait). Closed loop uses the simulated
trunk's yaw and yaw rate (what an ideal IMU/odometry reports).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from cpg_core.controller import LocomotionController
from cpg_core.steering import SteeredController, Steering, YawFeedback, load_speed_map, load_steering_config

from .physics import AiboSim


@dataclass(frozen=True)
class Drive:
    command: Callable[[float], tuple[float, float]]   # sim time (s) -> (linear.x m/s, angular.z rad/s)
    closed_loop: bool = True
    gait_at: Optional[Callable[[float], str]] = None
    auto_gait: bool = False                            # `gait: auto`: the commanded speed picks the gait
    steering_config: str = "steering.yaml"
    speed_map: Optional[dict] = None                   # gait -> GaitSpeedMap (default: the mapping's file)


class DriveSession:
    """Applies a Drive to the controller once per control tick and records commands and steering outputs."""

    def __init__(self, drive: Drive, ctrl: LocomotionController, mapping_name: str) -> None:
        cfg = load_steering_config(drive.steering_config, mapping=mapping_name)
        maps = drive.speed_map if drive.speed_map is not None else load_speed_map(mapping_name, cfg)
        self.drive = drive
        self.ctrl = ctrl
        self.steered = SteeredController(ctrl, Steering(cfg, maps, ctrl.profile))
        self.steered.set_auto_gait(drive.auto_gait)
        self.log: dict[str, list] = {k: [] for k in ("t", "speed_cmd", "yaw_rate_cmd", "frequency_hz", "stride",
                                                     "differential", "yaw_rate", "saturation", "gait")}

    def tick(self, t: float, dt: float, sim: AiboSim) -> None:
        if self.drive.gait_at is not None:
            self.ctrl.set_gait(self.drive.gait_at(t))
        v, w = self.drive.command(t)
        yaw = float(sim.roll_pitch_yaw()[2])
        yaw_rate = float(sim.base_velocity()[1][2])
        self.steered.check((v, 0.0, 0.0), (0.0, 0.0, w))
        fb = YawFeedback(yaw, yaw_rate) if self.drive.closed_loop else None
        out = self.steered.drive(dt, v, w, fb)
        log = self.log
        log["t"].append(t)
        log["speed_cmd"].append(v)
        log["yaw_rate_cmd"].append(w)
        log["frequency_hz"].append(self.ctrl.frequency_hz)
        log["stride"].append(math.nan if out is None else out.stride)
        log["differential"].append(math.nan if out is None else out.differential)
        log["yaw_rate"].append(yaw_rate)
        log["saturation"].append("" if out is None else out.speed_saturation)
        log["gait"].append(self.ctrl.gait)

    def series(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self.log.items()}
