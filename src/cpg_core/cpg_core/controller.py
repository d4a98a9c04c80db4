"""LocomotionController: the facade the ROS node and the simulator use (gait, frequency, amplitude -> joints).

It owns the 12-oscillator AIBO network (cpg_core.topology), the set-point scheduler that carries gait switches
(cpg_core.transitions) and the output mapping (cpg_core.mapping). Time is passed in: ``step(dt)`` advances by
dt seconds, sub-stepped so that no integration step exceeds ``integration.max_step_s``.

The targets are clamped to the joint limits and, with ``limit_velocity=True``, slew-limited to the profile's
max_velocity (cpg_core.limits; off by default, as in config/cpg_node.yaml: the raw eq. (4) output, whose excess
over max_velocity is still measured).

Commands (all validated first; a rejected command changes nothing):
- ``set_gait``: moves the phase pattern to the new gait and blends the joint mapping (centre, polarity x gain)
  with the same profile s(t); the intra-leg leads are part of the pattern, so they move with it.
  Mapping fields given as schedules (cpg_core.mapping) are evaluated at the current, slewing oscillator
  frequency and at an amplitude that slews to the command at ``commands.amplitude_rate_per_s``, so the targets
  stay continuous; a scheduled lead moves the phase set point with the command once a switch has arrived.
  joint_targets velocities include the schedules' and the blend's rates (the derivative of the target).
- ``set_frequency``: the oscillator frequency slews to the command at ``commands.frequency_rate_hz_per_s``.
  Until a frequency is commanded, the frequency follows the gait's mapping (``frequency_hz`` per gait).
- ``set_amplitude`` / ``stop`` / ``start``: change R of eq. (2); r follows smoothly (second order), the centres
  stay fixed, so ``stop`` ramps to the stance pose (the mapping centres) and ``start`` back.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Callable, cast

import numpy as np

from .errors import CpgConfigError, finite, finite_range, integer
from .feedback import FeedbackConfig, SensoryFeedback
from .foot_path import FootPathMapper, FootPathPoint, ResolvedFootPath
from .gaits import GaitTable, load_gait_table
from .limits import VelocityLimiter
from .mapping import MappingPoint, MappingProfile, load_mapping
from .network import TWO_PI, check_dt
from .network_config import NetworkConfig, load_network_config
from .profile import RobotProfile, load_robot_profile
from .topology import AiboTopology, aibo_network
from .transitions import PatternScheduler

_IDENTITY_SWING = np.array([[1.0], [0.0]])
MAX_PERTURBATION_S = 60.0   # longest hold `perturb` accepts (a sanity bound on a test input, not a tuning)


@dataclass(slots=True)
class JointTargets:
    positions: np.ndarray    # (12,) rad, clamped to the profile limits (then slew-limited if limit_velocity)
    velocities: np.ndarray   # (12,) rad/s, analytic derivative of the unclamped target, capped at max_velocity
    #                          (= ±max_velocity while a joint is slew-limited; see cpg_core.limits)
    clamped: int             # joints clamped in this step


@dataclass(frozen=True)
class ControllerState:
    phases: np.ndarray       # (12,) in [0, 2 pi)
    amplitudes: np.ndarray   # (12,) r
    outputs: np.ndarray      # (12,) s = r sin(theta) / R_ref
    oscillator_names: tuple[str, ...]
    gait: str
    transition_in_progress: bool


class _Blend:
    """The mapping in force: the target gait's (scheduled) mapping plus a decaying offset from a switch.

    On a switch the arrays in force (joint mappings: centre and polarity x gain; foot paths: the loci's fields)
    are snapshotted and stored as an offset from the new gait's arrays at the same command; the offset is then
    faded out with (1 - s(t)) of the transition. With fixed commands this is exactly the linear blend old -> new;
    while the frequency or amplitude also moves, the new gait's schedule is followed and the offset still
    vanishes at s = 1, so the targets stay continuous.
    """

    def __init__(self, target: Any, frequency_hz: float, amplitude: float,
                 arrays: Callable[[Any], tuple[np.ndarray, ...]]) -> None:
        self._arrays = arrays                    # a point -> the arrays that blend
        self.target = target
        self._key: tuple[float, float] | None = None
        self.point = target.at(frequency_hz, amplitude)
        self.offsets = tuple(np.zeros_like(x) for x in arrays(self.point))

    def evaluate(self, frequency_hz: float, amplitude: float) -> Any:
        """The target gait's mapping at this command (cached: schedules only cost when the command moves)."""
        key = (frequency_hz, amplitude)
        if self.target.scheduled and key != self._key:
            self.point = self.target.at(frequency_hz, amplitude)
            self._key = key
        return self.point

    def in_force(self, weight: float) -> tuple[np.ndarray, ...]:
        """The arrays with the switch offset weighted by ``weight`` = 1 - s."""
        now = self._arrays(self.point)
        if weight == 0.0:
            return now
        return tuple(x + weight * o for x, o in zip(now, self.offsets))

    def retarget(self, target: Any, frequency_hz: float, amplitude: float, weight: float) -> None:
        before = self.in_force(weight)
        self.target, self._key = target, None
        self.point = target.at(frequency_hz, amplitude)
        self.offsets = tuple(b - x for b, x in zip(before, self._arrays(self.point)))


def _joint_arrays(p: MappingPoint) -> tuple[np.ndarray, ...]:
    return p.centre, p.signed_gain


def _foot_arrays(p: FootPathPoint) -> tuple[np.ndarray, ...]:
    return (p.values,)


class _SwingModulation:
    """Steering hook: joint swing = a * (r sin theta) + b * (r cos theta) per joint, slewed to a target (a, b).

    (a, b) = (1, 0) is the mapping as configured; (k, 0) scales a leg's stride; a negative scale with a phase
    term plays a stride backwards. The oscillators are untouched, so the footfall pattern is kept.
    """

    def __init__(self, n: int) -> None:
        self.coeff = np.zeros((2, n))
        self.coeff[0] = 1.0
        self.target = self.coeff.copy()
        self.rate = np.zeros_like(self.coeff)   # d(coeff)/dt of the last sub-step
        self.slew = math.inf                     # max |d(coeff)/dt|, 1/s
        self.moving = False
        self.active = False                      # anything but the plain mapping in force (or moving)

    def set(self, in_phase: np.ndarray, quadrature: np.ndarray, rate_per_s: float) -> None:
        target = np.array([in_phase, quadrature], dtype=float)
        if target.shape != self.coeff.shape or not np.all(np.isfinite(target)):
            raise CpgConfigError("swing modulation", target, f"2 x {self.coeff.shape[1]} finite coefficients")
        if not (rate_per_s > 0):
            raise CpgConfigError("swing modulation rate", rate_per_s, "a rate > 0 per second (inf: at once)")
        self.target, self.slew = target, float(rate_per_s)
        self.moving = not np.array_equal(self.coeff, self.target)
        self.active = True

    def advance(self, h: float) -> None:
        delta = self.target - self.coeff
        limit = self.slew * h
        step = np.clip(delta, -limit, limit)
        self.coeff = self.coeff + step
        self.rate = step / h
        self.moving = bool(np.any(step != delta))
        if not self.moving and not step.any():
            self.rate[:] = 0.0
            self.active = not np.array_equal(self.coeff, _IDENTITY_SWING.repeat(self.coeff.shape[1], axis=1))


class LocomotionController:
    """Gait, frequency and amplitude commands in, 12 joint targets (rad, rad/s) out. See module docstring."""

    def __init__(self, profile: RobotProfile | str | os.PathLike = "aibo_ers7",
                 gaits: GaitTable | str | os.PathLike = "gaits.yaml",
                 mapping: MappingProfile | str | os.PathLike = "paper",
                 network: NetworkConfig | str | os.PathLike = "cpg_network.yaml",
                 gait: str = "walk", frequency_hz: float | None = None, amplitude: float = 1.0,
                 frequency_range_hz: tuple[float, float] | None = None,
                 amplitude_range: tuple[float, float] | None = None, limit_velocity: bool = False) -> None:
        self.profile = profile if isinstance(profile, RobotProfile) else load_robot_profile(profile)
        self.gait_table = load_gait_table(gaits)
        self.mapping = load_mapping(mapping, self.profile)
        self.config = load_network_config(network)
        # the command ranges: the network file's `commands:` unless given (cpg_node passes its parameters)
        self.frequency_range_hz = self.config.frequency_range_hz if frequency_range_hz is None \
            else finite_range("frequency_range_hz", frequency_range_hz, 0.0, strict=True)
        self.amplitude_range = self.config.amplitude_range if amplitude_range is None \
            else finite_range("amplitude_range", amplitude_range, 0.0)
        for g in self.mapping.resolved:
            if g is not None and g not in self.gait_table:
                raise CpgConfigError(f"mapping {self.mapping.name} gaits", g, f"one of {list(self.gait_table.names)}")
        self._maps = {g: self.mapping.for_gait(g) for g in self.gait_table.names}
        self._gait = self.gait_table.get(gait).name
        self._frequency_command = None if frequency_hz is None else self._check_frequency(frequency_hz)
        self._amplitude = self._check_amplitude(amplitude)
        self._check_frequency(self.frequency_hz)

        self._schedule_amplitude = self._amplitude   # the amplitude the schedules see: slews to the command
        spec = self.config.aibo
        self._rref = spec.amplitude_ref
        self.topology = AiboTopology(self.profile, self.gait_table.legs)
        self._omega = TWO_PI * self.frequency_hz
        pattern = self._pattern(self._gait)
        self._lead_key = (self._omega, self._schedule_amplitude)
        self.network = aibo_network(self.topology, spec, self._omega, pattern, self._amplitude,
                                    method=self.config.method)
        self.scheduler = PatternScheduler(self.network, self.topology.parents, pattern, self.config.transition,
                                          body=self.topology.body)
        self._blend = _Blend(self._maps[self._gait], self.frequency_hz, self._amplitude, _joint_arrays)
        self._feet: FootPathMapper | None = None   # a foot-path mapping (cpg_core.foot_path) drives the feet
        path = self._maps[self._gait].foot_path
        if path is not None:
            j1 = [self.topology.names.index(self.profile.joint(leg, "j1").name) for leg in self.profile.legs]
            self._feet = FootPathMapper(self.profile, np.array(j1))
            self._foot_blend = _Blend(path, self.frequency_hz, self._amplitude, _foot_arrays)
        self._running = True
        self._hold_remaining = 0.0
        self._max_step = self.config.max_step_s
        self._omega_rate = TWO_PI * self.config.frequency_rate_hz_per_s
        self._omega_slew = 0.0            # d omega / dt at the end of the last step (rad/s^2)
        self._amplitude_rate = self.config.amplitude_rate_per_s
        self._amplitude_slew = 0.0        # d (schedule amplitude) / dt at the end of the last step
        self._lower, self._upper = self.profile.lower, self.profile.upper
        self.clamp_count = 0
        self.time = 0.0
        self._scratch = tuple(np.zeros(self.network.n) for _ in range(4))
        self._inv_rref = 1.0 / self._rref
        self._state_views = tuple(self.network.y[:, 0])   # theta, r, dr/dt of the (only) network
        self._steer = _SwingModulation(self.network.n)   # steering hook (cpg_core.steering); identity by default
        self.feedback: SensoryFeedback | None = None     # sensory feedback (cpg_core.feedback), see enable_feedback
        self._last = self._targets()
        self.clamp_count = 0   # count clamps of steps only
        # limit_velocity: targets never move faster than the profile's max_velocity (cpg_core.limits); off, the
        # raw eq. (4) targets go out and the limiter only measures how far they exceed it (for diagnostics).
        self.velocity_limiter = VelocityLimiter(self.profile.max_velocity, self._last.positions,
                                                enforce=limit_velocity)

    # ---- read-only properties ------------------------------------------------------------------------------
    @property
    def joint_names(self) -> tuple[str, ...]:
        return self.profile.joint_names

    @property
    def oscillator_names(self) -> tuple[str, ...]:
        return self.topology.names

    @property
    def gait_names(self) -> tuple[str, ...]:
        return self.gait_table.names

    @property
    def gait(self) -> str:
        return self._gait

    @property
    def frequency_hz(self) -> float:
        """The commanded gait frequency (or the current gait's mapping default if none was commanded)."""
        if self._frequency_command is not None:
            return self._frequency_command
        return self._maps[self._gait].frequency_hz

    @property
    def amplitude(self) -> float:
        return self._amplitude

    @property
    def running(self) -> bool:
        return self._running

    @property
    def transition_in_progress(self) -> bool:
        return self.scheduler.in_progress()

    # ---- commands --------------------------------------------------------------------------------------------
    def _check_frequency(self, frequency_hz: Any) -> float:
        lo, hi = self.frequency_range_hz
        return finite("frequency_hz", frequency_hz, lo, hi, f"a finite frequency in Hz within [{lo}, {hi}]")

    def _check_amplitude(self, amplitude: Any) -> float:
        lo, hi = self.amplitude_range
        return finite("amplitude", amplitude, lo, hi, f"a finite swing scale within [{lo}, {hi}] (1.0 = nominal)")

    def _pattern(self, gait: str) -> np.ndarray:
        m = self._maps[gait]
        lead = m.at(self._omega / TWO_PI, self._schedule_amplitude).lead_cycles if m.lead_scheduled \
            else m.lead_cycles
        return self.topology.pattern(self.gait_table.get(gait), lead)

    def _follow_lead_schedule(self) -> None:
        """A scheduled intra-leg lead moves the set point with the command (once any switch has arrived)."""
        key = (self._omega, self._schedule_amplitude)
        if key != self._lead_key and self.scheduler.transition is None:
            self._lead_key = key
            self.scheduler.move_set_point(self._pattern(self._gait))

    def set_gait(self, gait: str) -> None:
        """Start a smooth transition to ``gait`` (no-op if it is already the target gait)."""
        name = self.gait_table.get(gait).name
        if name == self._gait:
            return
        if self._frequency_command is None:
            self._check_frequency(self._maps[name].frequency_hz)
        self._gait = name
        weight = 1.0 - self.scheduler.blend if self.scheduler.transition is not None else 0.0
        self._blend.retarget(self._maps[name], self._omega / TWO_PI, self._schedule_amplitude, weight)
        if self._feet is not None:
            self._foot_blend.retarget(cast(ResolvedFootPath, self._maps[name].foot_path), self._omega / TWO_PI,
                                      self._schedule_amplitude, weight)
        self.scheduler.switch(self._pattern(name))
        if self.feedback is not None:
            self.feedback.set_gait(name)
        self._lead_key = (self._omega, self._schedule_amplitude)

    def set_frequency(self, frequency_hz: float) -> None:
        self._frequency_command = self._check_frequency(frequency_hz)

    def set_amplitude(self, amplitude: float) -> None:
        self._amplitude = self._check_amplitude(amplitude)
        if self._running:
            self.network.set_amplitude(self._amplitude * self._rref)

    def set_swing_modulation(self, in_phase: np.ndarray, quadrature: np.ndarray,
                             rate_per_s: float = math.inf) -> None:
        """Steering hook: swing of joint k = in_phase[k] r sin(theta_k) + quadrature[k] r cos(theta_k) (x gain).

        Profile order; the coefficients slew to the new values at ``rate_per_s`` (per second). cpg_core.steering
        computes them (stride per side, time-reversed strides); (1, 0) everywhere is the plain mapping.
        """
        self._steer.set(in_phase, quadrature, rate_per_s)

    def enable_feedback(self, config: FeedbackConfig | str | os.PathLike = "feedback.yaml") -> SensoryFeedback:
        """Attach sensory feedback (cpg_core.feedback); feed it through the returned object's set_loads /
        set_attitude. With every gain 0 the controller stays exactly the open-loop one."""
        self.feedback = SensoryFeedback(self.profile, config, mapping=self.mapping.name)
        self.feedback.set_gait(self._gait)
        return self.feedback

    @property
    def swing_modulation(self) -> np.ndarray:
        """(2, 12): the in-phase and quadrature coefficients in force."""
        return self._steer.coeff.copy()

    def stop(self) -> None:
        """Ramp the swing to zero (stance pose = mapping centres); the oscillators keep their phases."""
        self._running = False
        self.network.set_amplitude(0.0)

    def start(self) -> None:
        self._running = True
        self.network.set_amplitude(self._amplitude * self._rref)

    def perturb(self, oscillator_index: int, duration_s: float) -> None:
        """Hold one oscillator's state (phase, amplitude) for ``duration_s`` seconds (paper Fig. 5)."""
        n = self.network.n
        oscillator_index = integer("oscillator_index", oscillator_index, 0, n - 1)
        d = finite("duration_s", duration_s, 0.0, MAX_PERTURBATION_S,
                     f"a finite duration in seconds within [0, {MAX_PERTURBATION_S:g}]")
        mask = np.zeros(n, dtype=bool)
        mask[int(oscillator_index)] = d > 0.0
        self.network.hold(mask)
        self._hold_remaining = d

    # ---- time ------------------------------------------------------------------------------------------------
    def step(self, dt: float) -> JointTargets:
        """Advance by dt seconds and return the joint targets at the new time."""
        dt = check_dt(dt, self.config.max_dt_s)
        steps = max(1, math.ceil(dt / self._max_step - 1e-9))
        h = dt / steps
        net, sched = self.network, self.scheduler
        omega_target = TWO_PI * self.frequency_hz
        lead_scheduled = self._maps[self._gait].lead_scheduled
        fb, theta = self.feedback, self._state_views[0]
        for _ in range(steps):
            if sched.transition is not None:
                sched.advance(h)
            self._omega_slew = 0.0
            if self._omega != omega_target:
                delta = omega_target - self._omega
                limit = self._omega_rate * h
                self._omega = omega_target if abs(delta) <= limit else self._omega + math.copysign(limit, delta)
                self._omega_slew = math.copysign(self._omega_rate, delta) if abs(delta) > limit else 0.0
                sched.set_base_omega(self._omega)
            if self._steer.active:
                self._steer.advance(h)
            self._slew_schedule_amplitude(h)
            if lead_scheduled:
                self._follow_lead_schedule()
            net.step(h)
            if fb is not None and fb.advance(h, theta, self._omega, net.held if self._hold_remaining > 0.0 else None):
                net.invalidate()
            if self._hold_remaining > 0.0:
                self._hold_remaining -= h
                if self._hold_remaining <= 1e-12:
                    self._hold_remaining = 0.0
                    net.hold(np.zeros(net.n, dtype=bool))
        self.time += dt
        self._last = self._limited(self._targets(), dt)
        return self._last

    def _limited(self, targets: JointTargets, dt: float) -> JointTargets:
        pos, vel, _ = self.velocity_limiter.apply(targets.positions, targets.velocities, dt)
        if not self.velocity_limiter.enforce:
            return targets
        return JointTargets(pos, vel, targets.clamped)

    def _slew_schedule_amplitude(self, h: float) -> None:
        delta = self._amplitude - self._schedule_amplitude
        limit = self._amplitude_rate * h
        if delta == 0.0:
            self._amplitude_slew = 0.0
        elif abs(delta) <= limit:
            self._schedule_amplitude, self._amplitude_slew = self._amplitude, 0.0
        else:
            self._schedule_amplitude += math.copysign(limit, delta)
            self._amplitude_slew = math.copysign(self._amplitude_rate, delta)

    def _targets(self) -> JointTargets:
        net = self.network
        theta, r, rdot = self._state_views
        thdot = net.state_derivative()[0, 0]       # reused as the next step's first RK stage
        fb = self.feedback
        if fb is not None and fb.phase_engaged:
            thdot = thdot + fb.phase_rate          # the phase rate the feedback adds (cpg_core.feedback)
        weight = 1.0 - self.scheduler.blend if self.scheduler.transition is not None else 0.0
        if self._feet is not None:
            raw, vel, unreachable = self._foot_swing(theta, thdot, r, rdot, weight)
        else:
            (raw, vel), unreachable = self._joint_swing(theta, thdot, r, rdot, weight), 0
        if fb is not None and fb.correction.any():   # posture reflex: shifted centres (its rate not in vel)
            raw += fb.correction
        pos = np.minimum(raw, self._upper)
        np.maximum(pos, self._lower, out=pos)
        clamped = int(np.count_nonzero(pos != raw)) + unreachable
        self.clamp_count += clamped
        return JointTargets(pos, vel, clamped)

    def _joint_swing(self, theta, thdot, r, rdot, weight: float) -> tuple[np.ndarray, np.ndarray]:
        """Eq. (4): centre + gain x r sin(theta) per joint, and its time derivative."""
        sin, cos, rs, rsdot = self._scratch
        np.sin(theta, out=sin)
        np.cos(theta, out=cos)
        np.multiply(r, sin, out=rs)                # r sin(theta) = R_ref s
        np.multiply(r, cos, out=rsdot)
        rsdot *= thdot
        rsdot += rdot * sin                        # d/dt (r sin theta)
        b, sched = self._blend, self.scheduler
        p = b.evaluate(self._omega / TWO_PI, self._schedule_amplitude)
        centre, signed_gain = b.in_force(weight)
        gain = signed_gain * self._inv_rref        # per unit of r sin(theta)
        if self._steer.active:   # steering (cpg_core.steering) in force
            rs, rsdot = self._steered_swing(rs, rsdot, sin, cos, r, rdot, thdot)
        raw = gain * rs
        raw += centre
        vel = gain * rsdot
        if weight != 0.0 or sched.blend_rate != 0.0:   # d/dt of the fading switch offset
            vel -= sched.blend_rate * (b.offsets[0] + b.offsets[1] * (rs * self._inv_rref))
        if self._omega_slew != 0.0 or self._amplitude_slew != 0.0:   # schedules moving with the command
            fdot = self._omega_slew / TWO_PI
            vel += fdot * p.dcentre_df + self._amplitude_slew * p.dcentre_da
            vel += (fdot * p.dgain_df + self._amplitude_slew * p.dgain_da) * (rs * self._inv_rref)
        return raw, vel

    def _foot_swing(self, theta, thdot, r, rdot, weight: float) -> tuple[np.ndarray, np.ndarray, int]:
        """A foot-path mapping (cpg_core.foot_path): the feet's loci in force, through inverse kinematics."""
        b, sched, feet = self._foot_blend, self.scheduler, cast(FootPathMapper, self._feet)
        p = b.evaluate(self._omega / TWO_PI, self._schedule_amplitude)
        (values,) = b.in_force(weight)
        d_values = np.zeros_like(values)
        if weight != 0.0 or sched.blend_rate != 0.0:
            d_values -= sched.blend_rate * b.offsets[0]
        if self._omega_slew != 0.0 or self._amplitude_slew != 0.0:
            d_values += (self._omega_slew / TWO_PI) * p.d_df + self._amplitude_slew * p.d_da
        j1 = feet.j1
        stride, d_stride = self._steer.coeff[0][j1], self._steer.rate[0][j1]   # the J1 stride scale per leg
        return feet.targets(values, d_values, theta, thdot, r, rdot, self._rref, stride, d_stride)

    def _steered_swing(self, rs, rsdot, sin, cos, r, rdot, thdot) -> tuple[np.ndarray, np.ndarray]:
        """a r sin(theta) + b r cos(theta) and its time derivative (with the coefficients' slew)."""
        (a, b), (da, db) = self._steer.coeff, self._steer.rate
        rc = r * cos
        rcdot = rdot * cos - rs * thdot            # d/dt (r cos theta)
        swing = a * rs + b * rc
        swing_dot = a * rsdot + b * rcdot + da * rs + db * rc
        return swing, swing_dot

    @property
    def targets(self) -> JointTargets:
        """The targets returned by the last `step` (or at construction)."""
        return self._last

    def state(self) -> ControllerState:
        net = self.network
        phases = np.mod(net.theta, TWO_PI)
        phases[phases >= TWO_PI] = 0.0   # mod of a tiny negative number rounds up to 2 pi
        return ControllerState(phases, net.r.copy(), (net.r * np.sin(net.theta)) / self._rref,
                               self.topology.names, self._gait, self.transition_in_progress)
