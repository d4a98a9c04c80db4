"""Run a gait open loop without ROS: cpg_core's LocomotionController and the PyBullet AIBO in one process.

    from sim_bridge.runner import run_gait
    m = run_gait("trot", 20.0, mapping="sim_tuned")
    m.forward_speed_mps, m.footfall_lag, m.fell

Only the simulation loop lives here; the ``sim_gait_metrics`` command is sim_bridge.metrics_cli, the tables
sim_bridge.metrics_table and the README pictures sim_bridge.report. Defaults come from the ``runner`` section of
config/sim_physics.yaml.
"""
from __future__ import annotations

import time
from typing import Any

import numpy as np

from cpg_core.config import load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.errors import CpgConfigError
from cpg_core.gaits import load_gait_table
from cpg_core.mapping import MappingProfile, load_mapping

from .drive import Drive, DriveSession
from .metrics import LEGS, GaitMetrics, compute_metrics
from .physics import AiboSim


def runner_defaults(config: str = "sim_physics.yaml") -> dict[str, Any]:
    """The runner section of the physics config (controller rate, duration, warm-up, default mapping...)."""
    return dict(load_yaml(config)["runner"])


def run_gait(gait: str, duration_s: float | None = None, mapping: str | MappingProfile | None = None,
             controller_rate_hz: float | None = None, seed: int | None = 0, friction: float | None = None,
             torque_limit_nm: float | None = None, frequency_hz: float | None = None, amplitude: float = 1.0,
             warmup_s: float | None = None, record_series: bool = False, stop_on_fall: bool = True,
             profile: str = "aibo_ers7", config: str = "sim_physics.yaml", gaits: str = "gaits.yaml",
             sim: AiboSim | None = None, mass_scale: float = 1.0,
             drive: "Drive | None" = None) -> GaitMetrics:
    """Simulate one gait for duration_s (simulated seconds) as fast as possible and measure it.

    The controller runs at controller_rate_hz; between two controller ticks the physics runs
    1 / (rate * timestep) steps with the targets held, as a servo bus would. Foot contacts, the trunk pose and the
    joint power are sampled once per controller tick (5 ms at 200 Hz = 0.01 cycle at 2 Hz: fine enough for
    footfall lags, and contact runs shorter than contact_debounce_cycles are chatter anyway). ``mapping`` is a profile name
    (config/mapping_<name>.yaml), a path or a MappingProfile. ``seed`` adds small start-pose noise (None: none).
    A fall ends the run early (``stop_on_fall``); metrics cover the time up to the fall.
    Pass ``sim`` to reuse a simulator (it is reset, and not closed; its friction, torque limit and mass scale
    are the ones it was built with). ``mass_scale`` multiplies every link's mass and inertia.
    ``drive`` (sim_bridge.drive.Drive) steers with velocity commands, closed loop on the simulated yaw if it
    says so; its log is ``series["drive"]``.
    """
    defaults = runner_defaults(config)
    duration_s = float(defaults["duration_s"] if duration_s is None else duration_s)
    mapping = defaults["mapping"] if mapping is None else mapping
    rate = float(defaults["controller_rate_hz"] if controller_rate_hz is None else controller_rate_hz)
    warmup_s = float(defaults["warmup_s"] if warmup_s is None else warmup_s)
    if not np.isfinite(duration_s) or duration_s <= 0:
        raise CpgConfigError("duration_s", duration_s, "a positive simulated time in seconds")
    if not np.isfinite(rate) or rate <= 0:
        raise CpgConfigError("controller_rate_hz", rate, "a positive rate in Hz")

    own_sim = sim is None
    if sim is None:
        sim = AiboSim(profile=profile, config=config, friction=friction, torque_limit_nm=torque_limit_nm,
                      mass_scale=mass_scale)
    try:
        substeps = int(round(1.0 / (rate * sim.dt)))
        if substeps < 1 or abs(substeps * sim.dt * rate - 1.0) > 1e-6:
            raise CpgConfigError("controller_rate_hz", rate,
                                 f"a rate whose period is a whole number of physics steps of {sim.dt} s")
        map_profile = mapping if isinstance(mapping, MappingProfile) else load_mapping(mapping, sim.profile)
        ctrl = LocomotionController(profile=sim.profile, gaits=gaits, mapping=map_profile, gait=gait,
                                    frequency_hz=frequency_hz, amplitude=amplitude)
        table = load_gait_table(gaits)
        control_dt = substeps * sim.dt
        session = None if drive is None else DriveSession(drive, ctrl, map_profile.name)
        first = ctrl.step(control_dt)
        sim.reset(positions=first.positions, seed=seed)
        started = time.perf_counter()  # wall time of the gait loop (set-up and settling excluded)

        n_ticks = int(round(duration_s / control_dt))
        t = np.empty(n_ticks)
        xyz, quat, power = np.empty((n_ticks, 3)), np.empty((n_ticks, 4)), np.empty(n_ticks)
        contacts = np.empty((n_ticks, 4), dtype=bool)
        clamped = first.clamped
        targets = first
        done = 0
        for k in range(n_ticks):
            clamped += sim.set_targets(targets.positions)
            sim.step(substeps)
            contacts[k] = sim.foot_contacts()[0]
            _, vel, eff = sim.joint_states()
            pos, orn = sim.base_pose()
            t[k], xyz[k], quat[k], power[k] = sim.sim_time, pos, orn, float(np.sum(np.abs(eff * vel)))
            done = k + 1
            if stop_on_fall and sim.fallen((pos, orn)):
                break
            if session is not None:
                session.tick(sim.sim_time, control_dt, sim)
            targets = ctrl.step(control_dt)
        wall = time.perf_counter() - started
        cfg_friction = sim.friction
        metrics = compute_metrics(
            gait=gait, mapping=map_profile.name, frequency_hz=ctrl.frequency_hz,
            expected_lags={leg: table[gait].lag(leg) for leg in LEGS},
            t=t[:done], xyz=xyz[:done], quat=quat[:done], power_w=power[:done],
            contact_t=t[:done], contacts=contacts[:done],
            nominal_height=sim.nominal_height, mass_kg=sim.total_mass, warmup_s=warmup_s,
            friction=cfg_friction, clamped_targets=clamped, debounce_cycles=float(defaults["contact_debounce_cycles"]),
            max_tilt_rad=sim.max_tilt_rad, min_height_fraction=sim.min_height_fraction,
            keep_series=record_series)
        metrics.wall_time_s = wall
        if session is not None and record_series:
            metrics.series["drive"] = session.series()
        return metrics
    finally:
        if own_sim:
            sim.close()
