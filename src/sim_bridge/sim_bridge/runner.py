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
from dataclasses import dataclass
from typing import Any, Callable, cast

import numpy as np

from cpg_core.config import find_config, load_node_parameters, load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.errors import CpgConfigError, finite
from cpg_core.gaits import load_gait_table
from cpg_core.mapping import MappingProfile, load_mapping
from cpg_core.network_config import load_network_config
from cpg_core.profile import RobotProfile

from .disturbances import Terrain
from .drive import Drive, DriveSession
from .feedback_loop import FeedbackSession, Push, PushSchedule
from .metrics import GaitMetrics, compute_metrics
from .physics import AiboSim
from .robot_model import runner_overrides

_PARSED: dict[tuple[str, str], tuple[float, Any]] = {}


def _parsed(kind: str, name: str, load: Callable[[str], Any]) -> Any:
    """A config file parsed once per process and reused while its file is unchanged (tuning runs are short)."""
    path = find_config(name)
    mtime = path.stat().st_mtime_ns
    hit = _PARSED.get((kind, str(path)))
    if hit is None or hit[0] != mtime:
        hit = _PARSED[(kind, str(path))] = (mtime, load(str(path)))
    return hit[1]


def runner_defaults(config: str = "sim_physics.yaml", profile: RobotProfile | str | None = None) -> dict[str, Any]:
    """The runner section of the physics config (controller rate, duration, warm-up, default mapping...), with a
    robot profile's overrides (its ``simulation.physics.runner``, e.g. its own default mapping) if one is given."""
    defaults = dict(_parsed("yaml", config, load_yaml)["runner"])
    if profile is not None:
        defaults.update(runner_overrides(profile))
    return defaults


@dataclass(frozen=True)
class TargetTrace:
    """An open-loop controller run as joint targets, one row per control tick: the runner can replay it.

    The controller never reads the robot, so every run with the same gait, mapping and command gets the same
    targets; a caller running one command on several grounds or robots (the tuner) computes them once.
    """
    gait: str
    mapping: str
    frequency_hz: float
    amplitude: float
    control_dt: float
    positions: np.ndarray    # (ticks, joints) rad, clamped to the profile's limits
    clamped: np.ndarray      # (ticks,) joints clamped in each tick


def make_controller(gait: str, mapping: MappingProfile, profile: Any, gaits: str = "gaits.yaml",
                    frequency_hz: float | None = None, amplitude: float = 1.0, network: str = "cpg_network.yaml",
                    limit_velocity: bool | None = None) -> LocomotionController:
    """The controller cpg_node would run. ``limit_velocity`` None: cpg_node's ``limit_joint_velocity``
    (config/cpg_node.yaml), so the runner drives the robot with the targets the node would publish."""
    if limit_velocity is None:
        limit_velocity = bool(load_node_parameters(find_config("cpg_node.yaml"), "cpg_node")["limit_joint_velocity"])
    return LocomotionController(profile=profile, gaits=_parsed("gaits", gaits, load_gait_table), mapping=mapping,
                                network=_parsed("network", network, load_network_config), gait=gait,
                                frequency_hz=frequency_hz, amplitude=amplitude, limit_velocity=limit_velocity)


def controller_trace(gait: str, ticks: int, control_dt: float, mapping: MappingProfile, profile: Any,
                     gaits: str = "gaits.yaml", frequency_hz: float | None = None, amplitude: float = 1.0,
                     network: str = "cpg_network.yaml", limit_velocity: bool | None = None) -> TargetTrace:
    """Run the LocomotionController (`make_controller`) for ``ticks`` control periods (the first one included)
    and keep its targets."""
    ctrl = make_controller(gait, mapping, profile, gaits, frequency_hz, amplitude, network, limit_velocity)
    positions = np.empty((ticks, len(profile.joints)))
    clamped = np.empty(ticks, dtype=np.int64)
    for k in range(ticks):
        t = ctrl.step(control_dt)
        positions[k], clamped[k] = t.positions, t.clamped
    return TargetTrace(gait, mapping.name, ctrl.frequency_hz, amplitude, control_dt, positions, clamped)


def physics_steps_per_tick(controller_rate_hz: float, physics_dt: float) -> int:
    """Physics steps per control period; the period must be a whole number of them."""
    substeps = int(round(1.0 / (controller_rate_hz * physics_dt)))
    if substeps < 1 or abs(substeps * physics_dt * controller_rate_hz - 1.0) > 1e-6:
        raise CpgConfigError("controller_rate_hz", controller_rate_hz,
                             f"a rate whose period is a whole number of physics steps of {physics_dt} s")
    return substeps


def run_gait(gait: str, duration_s: float | None = None, mapping: str | MappingProfile | None = None,
             controller_rate_hz: float | None = None, seed: int | None = 0, friction: float | None = None,
             torque_limit_nm: float | None = None, frequency_hz: float | None = None, amplitude: float = 1.0,
             warmup_s: float | None = None, record_series: bool = False, stop_on_fall: bool = True,
             profile: str = "aibo_ers7", config: str = "sim_physics.yaml", gaits: str = "gaits.yaml",
             sim: AiboSim | None = None, mass_scale: float = 1.0, trace: TargetTrace | None = None,
             drive: Drive | None = None, feedback: Any = None, terrain: Terrain | None = None,
             pushes: tuple[Push, ...] | list[Push] = (),
             on_tick: Callable[[float, LocomotionController], None] | None = None) -> GaitMetrics:
    """Simulate one gait for duration_s (simulated seconds) as fast as possible and measure it.

    The controller runs at controller_rate_hz; between two controller ticks the physics runs
    1 / (rate * timestep) steps with the targets held, as a servo bus would. Foot contacts, the trunk pose and the
    joint power are sampled once per controller tick (5 ms at 200 Hz = 0.01 cycle at 2 Hz: fine enough for
    footfall lags, and contact runs shorter than contact_debounce_cycles are chatter anyway). ``mapping`` is a profile
    name (config/mapping_<name>.yaml), a path or a MappingProfile. ``seed`` adds small start-pose noise (None: none).
    A fall ends the run early (``stop_on_fall``); metrics cover the time up to the fall.
    Pass ``sim`` to reuse a simulator (it is reset, and not closed; its friction, torque limit and mass scale
    are the ones it was built with). ``mass_scale`` multiplies every link's mass and inertia.
    ``trace`` (from `controller_trace`, at least as long as the run, same control period) replays targets
    instead of running the controller; gait, mapping and command are then the trace's.
    ``drive`` (sim_bridge.drive.Drive) steers with velocity commands, closed loop on the simulated yaw if it
    says so; its log is ``series["drive"]``. A drive reads the robot, so it runs the controller live (no trace).
    ``feedback`` (a cpg_core.feedback config or file name, e.g. "feedback.yaml") closes the sensory feedback
    loop on the simulated foot forces and trunk attitude (sim_bridge.feedback_loop); live too.
    ``terrain`` (sim_bridge.disturbances.Terrain) is the ground of a simulator built here; ``pushes``
    (sim_bridge.feedback_loop.Push) push the trunk at given times. Heights in the metrics are above the ground.
    ``on_tick(sim time, controller)`` is called every tick with the live controller (to perturb or record it).
    """
    defaults = runner_defaults(config, profile if sim is None else sim.profile)
    duration_s = float(defaults["duration_s"] if duration_s is None else duration_s)
    mapping = defaults["mapping"] if mapping is None else mapping
    rate = float(defaults["controller_rate_hz"] if controller_rate_hz is None else controller_rate_hz)
    warmup_s = float(defaults["warmup_s"] if warmup_s is None else warmup_s)
    finite("duration_s", duration_s, 0.0, allowed="a positive simulated time in seconds", lo_open=True)
    finite("controller_rate_hz", rate, 0.0, allowed="a positive rate in Hz", lo_open=True)

    own_sim = sim is None
    if sim is None:
        sim = AiboSim(profile=profile, config=config, friction=friction, torque_limit_nm=torque_limit_nm,
                      mass_scale=mass_scale, terrain=terrain)
    try:
        substeps = physics_steps_per_tick(rate, sim.dt)
        control_dt = substeps * sim.dt
        n_ticks = int(round(duration_s / control_dt))
        session = ctrl = sensing = None
        if drive is not None or feedback is not None or on_tick is not None:
            if trace is not None:
                raise CpgConfigError("trace", "a trace",
                                     "none with a drive or feedback (a closed loop reads the robot)")
            map_profile = mapping if isinstance(mapping, MappingProfile) else load_mapping(mapping, sim.profile)
            ctrl = make_controller(gait, map_profile, sim.profile, gaits, frequency_hz, amplitude)
            session = DriveSession(drive, ctrl, map_profile.name) if drive is not None else None
            sensing = FeedbackSession(ctrl, feedback) if feedback is not None else None
            live = ctrl.step(control_dt)
            mapping_name, clamped_live = map_profile.name, live.clamped
            sim.reset(positions=live.positions, seed=seed)
            positions = np.empty((0, len(sim.joint_names)))   # the live controller gives the targets
        elif trace is None:
            map_profile = mapping if isinstance(mapping, MappingProfile) else load_mapping(mapping, sim.profile)
            trace = controller_trace(gait, n_ticks, control_dt, map_profile, sim.profile, gaits, frequency_hz,
                                     amplitude)
        elif abs(trace.control_dt - control_dt) > 1e-12 or len(trace.positions) < n_ticks:
            raise CpgConfigError("trace", f"{len(trace.positions)} ticks of {trace.control_dt} s",
                                 f"at least {n_ticks} ticks of {control_dt} s (this run)")
        if trace is not None:
            gait, mapping_name = trace.gait, trace.mapping
            positions = trace.positions
            sim.reset(positions=positions[0], seed=seed)
        table = _parsed("gaits", gaits, load_gait_table)
        started = time.perf_counter()  # wall time of the gait loop (set-up and settling excluded)

        t = np.empty(n_ticks)
        xyz, quat, power = np.empty((n_ticks, 3)), np.empty((n_ticks, 4)), np.empty(n_ticks)
        contacts = np.empty((n_ticks, 4), dtype=bool)
        done = 0
        push_schedule = PushSchedule(pushes)
        for k in range(n_ticks):
            sim.apply_targets(positions[k] if ctrl is None else live.positions)
            push_schedule.tick(sim)
            sim.step(substeps)
            contacts[k], forces = sim.foot_contacts()
            pos, orn = sim.base_pose()
            t[k], xyz[k], quat[k], power[k] = sim.sim_time, pos, orn, sim.joint_power()
            xyz[k, 2] -= sim.terrain.height_at(pos[0], pos[1])
            done = k + 1
            if stop_on_fall and sim.fallen((pos, orn)):
                break
            if ctrl is not None:
                if session is not None:
                    session.tick(sim.sim_time, control_dt, sim)
                if sensing is not None:
                    sensing.tick(sim, forces)
                if on_tick is not None:
                    on_tick(sim.sim_time, ctrl)
                live = ctrl.step(control_dt)
                clamped_live += live.clamped
        wall = time.perf_counter() - started
        metrics = compute_metrics(
            gait=gait, mapping=mapping_name,
            frequency_hz=cast(TargetTrace, trace).frequency_hz if ctrl is None else ctrl.frequency_hz,
            expected_lags={leg: table[gait].lag(leg) for leg in sim.profile.legs},
            t=t[:done], xyz=xyz[:done], quat=quat[:done], power_w=power[:done],
            contact_t=t[:done], contacts=contacts[:done],
            nominal_height=sim.nominal_height, mass_kg=sim.total_mass, warmup_s=warmup_s,
            friction=sim.friction,
            clamped_targets=(int(cast(TargetTrace, trace).clamped[:done].sum()) if ctrl is None
                             else int(clamped_live)),
            debounce_cycles=float(defaults["contact_debounce_cycles"]),
            max_tilt_rad=sim.max_tilt_rad, min_height_fraction=sim.min_height_fraction,
            keep_series=record_series, leg_length_m=sim.model.leg_length_m)
        metrics.wall_time_s = wall
        if session is not None and record_series:
            metrics.series["drive"] = session.series()
        return metrics
    finally:
        if own_sim:
            sim.close()
