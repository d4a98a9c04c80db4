"""Gait switches on the simulated AIBO: one open-loop run that goes through a sequence of gaits (no ROS).

    from sim_bridge.gait_switches import run_switch_sequence
    segments = run_switch_sequence(["walk", "trot", "walk"], frequency_hz=2.0, cycles_per_gait=2.0)
    [s.fell for s in segments]

Each segment starts with the switch to its gait (the first one with the start gait) and lasts cycles_per_gait
cycles; it records whether the robot fell, how long the controller's transition took and the trunk's progress.
The default sequence (config/gait_grid.yaml `switches`) is an Euler circuit of all 12 ordered switches.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cpg_core.config import load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.errors import CpgConfigError, finite
from cpg_core.mapping import MappingProfile, load_mapping

from .metrics import tilt_from_quaternions
from .physics import AiboSim
from .runner import runner_defaults

GRID_FILE = "gait_grid.yaml"


@dataclass(frozen=True)
class SwitchSegment:
    """One segment of a switch run: the switch from `previous` to `gait` and the cycles after it."""
    previous: str | None       # None for the start gait
    gait: str
    start_s: float
    fell: bool
    fall_time_s: float | None
    transition_s: float        # time until the controller's transition finished (0 for the start)
    forward_m: float           # trunk progress along the segment's start heading
    max_tilt_deg: float        # largest |roll| or |pitch| in the segment


def run_switch_sequence(sequence: Sequence[str] | None = None, frequency_hz: float | None = None,
                        cycles_per_gait: float | None = None, mapping: str | MappingProfile | None = None,
                        friction: float | None = None, seed: int | None = 0,
                        config: str = "sim_physics.yaml", gaits: str = "gaits.yaml") -> list[SwitchSegment]:
    """Run the gaits of `sequence` one after the other, switching every cycles_per_gait cycles.

    Defaults from config/gait_grid.yaml (`switches`) and the runner section of config/sim_physics.yaml. The run
    stops at a fall; the segments after it are not returned.
    """
    plan = load_yaml(GRID_FILE)["switches"]
    runner = runner_defaults(config)
    sequence = list(plan["sequence"] if sequence is None else sequence)
    frequency_hz = float(plan["frequency_hz"] if frequency_hz is None else frequency_hz)
    cycles = float(plan["cycles_per_gait"] if cycles_per_gait is None else cycles_per_gait)
    if not sequence:
        raise CpgConfigError("sequence", sequence, "a non-empty list of gait names")
    finite("cycles_per_gait", cycles, 0.0, allowed="a positive number of gait cycles", lo_open=True)
    with AiboSim(config=config, friction=friction) as sim:
        profile = mapping if isinstance(mapping, MappingProfile) else load_mapping(mapping or runner["mapping"],
                                                                                   sim.profile)
        ctrl = LocomotionController(profile=sim.profile, gaits=gaits, mapping=profile, gait=sequence[0],
                                    frequency_hz=frequency_hz)
        substeps = int(round(1.0 / (float(runner["controller_rate_hz"]) * sim.dt)))
        control_dt = substeps * sim.dt
        ticks = int(round(cycles / frequency_hz / control_dt))
        targets = ctrl.step(control_dt)
        sim.reset(positions=targets.positions, seed=seed)
        segments = []
        for k, gait in enumerate(sequence):
            if k:
                ctrl.set_gait(gait)
            start_s, transition_s = sim.sim_time, 0.0
            start_xy = None
            start_yaw = 0.0
            tilt, fall_time = 0.0, None
            for _ in range(ticks):
                sim.set_targets(targets.positions)
                sim.step(substeps)
                pos, orn = sim.base_pose()
                roll, pitch, yaw = (float(a[0]) for a in tilt_from_quaternions(np.asarray([orn])))
                if start_xy is None:
                    start_xy, start_yaw = np.asarray(pos[:2]), yaw
                tilt = max(tilt, abs(roll), abs(pitch))
                if ctrl.transition_in_progress:
                    transition_s = sim.sim_time - start_s
                if sim.fallen((pos, orn)):
                    fall_time = sim.sim_time
                    break
                targets = ctrl.step(control_dt)
            d = np.asarray(pos[:2]) - start_xy
            forward = float(math.cos(start_yaw) * d[0] + math.sin(start_yaw) * d[1])
            segments.append(SwitchSegment(sequence[k - 1] if k else None, gait, start_s, fall_time is not None,
                                          fall_time, transition_s, forward, math.degrees(tilt)))
            if fall_time is not None:
                break
        return segments
