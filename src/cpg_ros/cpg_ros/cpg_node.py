"""cpg_node: runs the cpg_core locomotion controller and publishes the 12 joint targets of the robot.

Run: ``ros2 run cpg_ros cpg_node [--ros-args --params-file <share>/cpg_ros/config/cpg_node.yaml]``.
Every default comes from config/cpg_node.yaml (see that file for the parameters and their ranges); all names
below are relative, so ``--ros-args -r __ns:=/robot1`` moves the whole interface under /robot1.

Published
  ``joint_targets``  sensor_msgs/JointState, reliable, depth 10, at ``rate_hz``: the robot profile's 12 joint
                     names in profile order, position (rad, clamped to the joint limits) and velocity (rad/s, the
                     analytic time derivative of the UNCLAMPED target, so not zero while a joint sits at a
                     limit); header.stamp = node clock (sim time under ``use_sim_time``).
                     Guarantee: no joint target moves faster than the profile's max_velocity: consecutive
                     positions differ by at most max_velocity x the integrated step, and |velocity| <=
                     max_velocity (cpg_core.limits; /diagnostics says how often and how much it limits),
                     unless ``limit_joint_velocity`` is false (then the raw eq. (4) targets).
  ``cpg/state``      sensor_msgs/JointState at ``state_rate_hz``, one entry per OSCILLATOR (name = oscillator
                     name): position = phase theta_i wrapped to [0, 2 pi) rad, velocity = phase rate dtheta_i/dt
                     in rad/s (measured between two state messages), effort = amplitude r_i (the oscillator's
                     radius state, dimensionless). JointState is used because ``ros2 topic echo`` prints it with
                     names and plotting tools graph its fields by name.
  ``cpg/outputs``    sensor_msgs/JointState at ``state_rate_hz``, position = normalised oscillator output
                     s_i = r_i sin(theta_i) / R_ref (dimensionless, +-1 at nominal amplitude).
  ``/diagnostics``   diagnostic_msgs/DiagnosticArray every ``diagnostics_period_s`` of wall time: gait,
                     frequency, amplitude, running/stopped, transition in progress, achieved rate and jitter,
                     clamped steps, the scheduling in force (``realtime_priority``: SCHED_FIFO for the
                     node's threads, cpg_node_kit.realtime) and the last rejected command with its reason.
Commands
  ``cpg/gait`` std_msgs/String, ``cpg/frequency`` std_msgs/Float64 (gait cycle frequency, Hz),
  ``cpg/amplitude`` std_msgs/Float64 (1.0 = nominal swing), services ``cpg/stop`` and ``cpg/start``
  (std_srvs/Trigger: ramp the swing to zero and hold the stance pose / ramp it back). The gait ``auto`` (where
  config/steering.yaml has ``auto_gait``) lets a cmd_vel drive pick walk or trot by its speed (cpg_core.auto_gait).
Sensed (sensory feedback, cpg_ros.sensory_feedback, off unless ``sensory_feedback``): ``foot_contacts``
  sensor_msgs/JointState (foot loads -> oscillator phases) and ``imu`` sensor_msgs/Imu (trunk tilt -> joint centres).
  Parameters ``gait``, ``frequency_hz``, ``amplitude`` and ``rate_hz`` can also be set with ``ros2 param set``
  (an integer is accepted for the floating-point ones); a topic command updates the parameter too, so
  ``ros2 param get`` always shows the value in force.
Bad input (unknown gait, a control character such as NUL in it, NaN, out of range, wrong type, an undeclared
parameter) is rejected with one reason text, quoting at most a short prefix of the value
(cpg_core.errors.quote): logged as an error,
returned by ``ros2 param set`` and shown in /diagnostics; the motion is left unchanged. The same rejection
repeated within ``reject_log_period_s`` is logged once, and a flood of bad commands costs a few lines a second
(cpg_node_kit.rejections).

Time: on wall-clock time the tick runs on a thread of its own (cpg_node_kit.tick_thread), on simulated time on
an executor timer that follows /clock; each tick integrates the MEASURED time since the previous tick,
clamped to ``max_tick_advance_s`` (at least two periods) after a stall, so the network never jumps; a clock that goes
backwards (simulator reset) skips one tick and restarts the measurement.
"""
from __future__ import annotations

from cpg_node_kit.stop import STOP

STOP.install()   # before the slow imports: a Ctrl-C from here on is a clean stop (cpg_node_kit.stop)

import sys  # noqa: E402
from contextlib import nullcontext  # noqa: E402
from typing import Any, Optional  # noqa: E402

import numpy as np  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult  # noqa: E402
from rclpy.clock import Clock, ClockType  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.serialization import deserialize_message  # noqa: E402
from rclpy.timer import Timer  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import Float64, String  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from cpg_core import CpgConfigError, LocomotionController, load_gait_table, load_network_config, wrap_pi  # noqa: E402
from cpg_core.auto_gait import AUTO  # noqa: E402
from cpg_core.errors import finite_range, integer  # noqa: E402
from cpg_core.profile import load_robot_profile  # noqa: E402
from cpg_core.steering import steering_for  # noqa: E402
from cpg_node_kit.diagnostics import OK, WARN, diagnostic_array, diagnostic_status  # noqa: E402
from cpg_node_kit.main import run_node  # noqa: E402
from cpg_node_kit.parameters import Derived, declare_parameters  # noqa: E402
from cpg_node_kit.polled_inputs import PolledInputs  # noqa: E402
from cpg_node_kit.realtime import MAX_PRIORITY, set_fifo_priority  # noqa: E402
from cpg_node_kit.rejections import RejectionLog  # noqa: E402
from cpg_node_kit.tick_thread import TickThread  # noqa: E402

from .cmd_vel import CmdVelInput  # noqa: E402
from .sensory_feedback import PARAMETERS as FEEDBACK_PARAMETERS  # noqa: E402
from .sensory_feedback import SensoryFeedbackInput  # noqa: E402
from .timing import RateMonitor, StepClock  # noqa: E402
from .validation import cdr_string, check_gait_command, check_number, gait_choices  # noqa: E402

NODE_NAME = "cpg_node"
PARAMS_FILE = "cpg_node.yaml"
# Parameters that can change while the node runs; every other parameter is read-only.
RUNTIME_PARAMETERS = ("gait", "frequency_hz", "amplitude", "rate_hz") + FEEDBACK_PARAMETERS
# Parameters whose default is the network file's `commands:` section, the one source of the command ranges.
COMMAND_RANGES = {
    "frequency_range_hz": Derived(
        lambda p: list(load_network_config(p["network_file"]).frequency_range_hz),
        "(read-only) allowed gait cycle frequency commands [min, max], Hz; default: network_file's "
        "commands.frequency_range_hz"),
    "amplitude_range": Derived(
        lambda p: list(load_network_config(p["network_file"]).amplitude_range),
        "(read-only) allowed amplitude commands [min, max]; zero is not an amplitude command: use the cpg/stop "
        "service; default: network_file's commands.amplitude_range"),
}

RELIABLE_10 = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)


class CpgNode(Node):
    """The ROS wiring around one `cpg_core.LocomotionController`; all dynamics live in the controller."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self._syncing = False   # True while the node itself writes parameters (no validation, no re-apply)
        self._limiter_reported = (0, 0)   # (ticks, limited ticks) at the last /diagnostics

        p = declare_parameters(self, PARAMS_FILE, runtime=RUNTIME_PARAMETERS, extra=COMMAND_RANGES)
        self.rejections = RejectionLog(self.get_logger(), check_number(
            "reject_log_period_s", p["reject_log_period_s"], (0.0, 3600.0), "s"))

        self.frequency_range_hz = finite_range("frequency_range_hz", p["frequency_range_hz"])
        self.amplitude_range = finite_range("amplitude_range", p["amplitude_range"])
        self.rate_range_hz = finite_range("rate_range_hz", p["rate_range_hz"])
        rate_hz = check_number("rate_hz", p["rate_hz"], self.rate_range_hz, "Hz")
        self.rate_hz = rate_hz
        state_rate_hz = check_number("state_rate_hz", p["state_rate_hz"], (0.1, rate_hz), "Hz")
        max_tick_advance_s = check_number("max_tick_advance_s", p["max_tick_advance_s"], (0.001, 1.0), "s")
        diag_period_s = check_number("diagnostics_period_s", p["diagnostics_period_s"], (0.1, 60.0), "s")
        frequency_hz = p["frequency_hz"]   # 0: the mapping's own frequency
        frequency_hz = None if frequency_hz == 0.0 else check_number("frequency_hz", frequency_hz,
                                                                     self.frequency_range_hz, "Hz")
        amplitude = check_number("amplitude", p["amplitude"], self.amplitude_range)
        steering = steering_for(str(p["mapping"]), load_robot_profile(p["profile"]), p["steering_file"])
        gait = check_gait_command(p["gait"], load_gait_table(p["gaits_file"]).names, steering)
        if steering.auto is not None and gait == AUTO:   # cmd_vel picks the gait; until it drives, auto's slowest
            gait = steering.auto.config.order[0]

        self.ctrl = LocomotionController(
            profile=p["profile"], gaits=p["gaits_file"], mapping=p["mapping"], network=p["network_file"],
            gait=gait, frequency_hz=frequency_hz, amplitude=amplitude,
            frequency_range_hz=self.frequency_range_hz, amplitude_range=self.amplitude_range,
            limit_velocity=p["limit_joint_velocity"])
        max_dt_s = self.ctrl.config.max_dt_s
        if max_tick_advance_s > max_dt_s:
            raise CpgConfigError("max_tick_advance_s", max_tick_advance_s,
                                 f"at most the network's max_dt_s ({max_dt_s:g} s)")
        self.profile_name = str(p["profile"])
        # sensor topics read by the tick itself, not by executor callbacks (cpg_node_kit.polled_inputs)
        self.sensor_inputs = PolledInputs(self)
        self.sensory = SensoryFeedbackInput(self, self.ctrl, p, self._reject,   # foot_contacts, imu -> reflexes
                                            self.sensor_inputs)
        self.cmd_vel = CmdVelInput(self, self.ctrl, p, steering, self._reject,  # cmd_vel + heading feedback
                                   self.sensor_inputs)
        if p["gait"] == AUTO:
            self.cmd_vel.steered.set_auto_gait(True)
        self._sync_parameters()   # parameters hold the values in force, as doubles where a double is meant
        self._describe_runtime_parameters()

        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)

        self._targets_pub = self.create_publisher(JointState, "joint_targets", RELIABLE_10)
        self._state_pub = self.create_publisher(JointState, "cpg/state", RELIABLE_10)
        self._outputs_pub = self.create_publisher(JointState, "cpg/outputs", RELIABLE_10)
        self._diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", RELIABLE_10)
        # raw: the gait text as it was on the wire; rclpy's conversion would end 'walk\0trot' at the NUL
        self.create_subscription(String, "cpg/gait", self._on_gait, RELIABLE_10, raw=True)
        self.create_subscription(Float64, "cpg/frequency", self._on_frequency, RELIABLE_10)
        self.create_subscription(Float64, "cpg/amplitude", self._on_amplitude, RELIABLE_10)
        self.create_service(Trigger, "cpg/stop", self._on_stop)
        self.create_service(Trigger, "cpg/start", self._on_start)

        self._targets_msg = JointState()
        self._targets_msg.name = list(self.ctrl.joint_names)
        self._state_period_ns = int(1e9 / state_rate_hz)
        self._next_state_ns = 0
        self._last_phases: Optional[np.ndarray] = None
        self._last_state_ns = 0
        self._max_tick_advance_s = max_tick_advance_s
        self._step_clock = StepClock(1.0 / rate_hz, self._effective_max_step(rate_hz))
        self._rate = RateMonitor(rate_hz)
        # The tick: on wall-clock time a thread of its own (cpg_node_kit.tick_thread: an executor timer cannot
        # keep 1 kHz in rclpy), which run_node starts, serialises with the callbacks and stops; on simulated
        # time an executor timer, which follows /clock.
        self.tick_thread: Optional[TickThread] = None
        self._timer: Optional[Timer] = None
        if self.get_parameter("use_sim_time").value:
            self._timer = self.create_timer(1.0 / rate_hz, self._on_tick)
        else:
            self.tick_thread = TickThread(1.0 / rate_hz, self._on_tick, name="cpg_tick",
                                          cpu=p["cpu_affinity"])   # checked there
        # Diagnostics run on wall (steady) time so they keep reporting while a simulator's /clock is paused.
        self.create_timer(diag_period_s, self._on_diagnostics, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.realtime = self._request_realtime(integer("realtime_priority", p["realtime_priority"], 0, MAX_PRIORITY,
                                                       f"0 (off) or a SCHED_FIFO priority 1..{MAX_PRIORITY}"))
        tick_cpu = -1 if self.tick_thread is None else self.tick_thread.cpu
        self.get_logger().info(
            f"publishing {len(self.ctrl.joint_names)} joint targets on {self._targets_pub.topic_name} at "
            f"{rate_hz:g} Hz: gait {self.ctrl.gait}, {self.ctrl.frequency_hz:g} Hz, amplitude "
            f"{self.ctrl.amplitude:g} (allowed gaits {list(self.ctrl.gait_names)}, frequency "
            f"{list(self.frequency_range_hz)} Hz, amplitude {list(self.amplitude_range)})"
            f"{'' if self.realtime == 'off' else '; scheduling ' + self.realtime}"
            f"{'' if tick_cpu == -1 else f'; tick on CPU {tick_cpu}'}")

    def destroy_node(self) -> None:
        self.sensor_inputs.destroy()   # not among the node's own entities: destroy_node would leave them
        super().destroy_node()

    def _request_realtime(self, priority: int) -> str:
        """SCHED_FIFO for every thread (cpg_node_kit.realtime: the tick at `priority`, the rest one below), after they
        all exist; refused: a warning."""
        try:
            realtime = set_fifo_priority(priority)
        except OSError as exc:
            self.get_logger().warning(f"realtime_priority {priority}: {exc.strerror}; running with normal scheduling")
            return f"refused: {exc.strerror}"
        if self.tick_thread is not None:
            self.tick_thread.realtime_priority = priority   # the loop above the node's other threads
        return realtime

    # ----------------------------------------------------------------------------------------- control loop
    def _on_tick(self) -> None:
        now = self.get_clock().now()
        now_ns = now.nanoseconds
        dt = self._step_clock.step(now_ns)
        if dt <= 0.0:   # the clock went backwards (simulator reset): restart the measurement
            return
        self.sensor_inputs.poll()   # the imu and foot_contacts messages since the last tick, in order
        self.cmd_vel.tick(dt, now_ns)
        targets = self.ctrl.step(dt)
        msg = self._targets_msg
        msg.header.stamp = now.to_msg()
        msg.position = targets.positions.tolist()
        msg.velocity = targets.velocities.tolist()
        self._targets_pub.publish(msg)
        self._rate.tick(now_ns)
        if now_ns >= self._next_state_ns:
            self._next_state_ns = now_ns + self._state_period_ns
            self._publish_state(now, now_ns)

    def _publish_state(self, now, now_ns: int) -> None:
        st = self.ctrl.state()
        phases = np.asarray(st.phases, dtype=float)
        if self._last_phases is not None and now_ns > self._last_state_ns:
            rate = wrap_pi(phases - self._last_phases) / ((now_ns - self._last_state_ns) * 1e-9)
        else:
            rate = np.zeros_like(phases)
        self._last_phases, self._last_state_ns = phases, now_ns
        names = list(st.oscillator_names)
        state = JointState(name=names, position=phases.tolist(), velocity=rate.tolist(),
                           effort=np.asarray(st.amplitudes, dtype=float).tolist())
        state.header.stamp = now.to_msg()
        self._state_pub.publish(state)
        outputs = JointState(name=names, position=np.asarray(st.outputs, dtype=float).tolist())
        outputs.header.stamp = state.header.stamp
        self._outputs_pub.publish(outputs)

    def _effective_max_step(self, rate_hz: float) -> float:
        """max_tick_advance_s, but never less than two periods: a normal tick at a low rate is not a stall."""
        return max(self._max_tick_advance_s, 2.0 / rate_hz)

    def _set_rate(self, rate_hz: float) -> None:
        if rate_hz == self.rate_hz:
            return
        self.rate_hz = rate_hz
        self._step_clock.nominal_step_s = 1.0 / rate_hz
        self._step_clock.max_tick_advance_s = self._effective_max_step(rate_hz)
        self._rate.reset(rate_hz)
        if self.tick_thread is not None:
            self.tick_thread.set_period(1.0 / rate_hz)
        elif self._timer is not None:
            self.destroy_timer(self._timer)
            self._timer = self.create_timer(1.0 / rate_hz, self._on_tick)

    # ------------------------------------------------------------------------------------------- commands
    def _check(self, name: str, value: Any) -> Any:
        """Validate a run-time command without applying it; raises CpgConfigError with the reason."""
        if name == "gait":
            return check_gait_command(value, self.ctrl.gait_names, self.cmd_vel.steered.steering)
        if name == "frequency_hz":
            return check_number(name, value, self.frequency_range_hz, "Hz")
        if name == "amplitude":
            return check_number(name, value, self.amplitude_range)
        if name == "rate_hz":
            return check_number(name, value, self.rate_range_hz, "Hz")
        if name in FEEDBACK_PARAMETERS:
            return self.sensory.check(name, value)
        raise CpgConfigError("parameter", name, f"one of {list(RUNTIME_PARAMETERS)} (the others are read-only)")

    def _apply(self, name: str, value: Any) -> None:
        value = self._check(name, value)
        self.cmd_vel.guard(name, value)
        if name == "gait":
            self.cmd_vel.steered.set_auto_gait(value == AUTO)
            if value != AUTO:
                self.ctrl.set_gait(value)
        elif name == "frequency_hz":
            self.ctrl.set_frequency(value)
        elif name == "amplitude":
            self.ctrl.set_amplitude(value)
        elif name == "rate_hz":
            self._set_rate(value)
        elif name in FEEDBACK_PARAMETERS:
            self.sensory.apply(name, value)

    def _command(self, source: str, name: str, value: Any) -> None:
        try:
            self._apply(name, value)
        except CpgConfigError as exc:
            self._reject(source, exc)
            return
        self._sync_parameters()

    def _reject(self, source: str, exc: Exception) -> None:
        kind = exc.parameter if isinstance(exc, CpgConfigError) else "command"
        self.rejections.reject(kind, str(exc), what=source, consequence="motion unchanged")

    def _on_gait(self, serialized: bytes) -> None:
        text = cdr_string(serialized)
        if text is None:   # not plain CDR: let rclpy decode it
            text = deserialize_message(serialized, String).data
        self._command(f"{self._subscription_name('cpg/gait')} command", "gait", text)

    def _on_frequency(self, msg: Float64) -> None:
        self._command(f"{self._subscription_name('cpg/frequency')} command", "frequency_hz", msg.data)

    def _on_amplitude(self, msg: Float64) -> None:
        self._command(f"{self._subscription_name('cpg/amplitude')} command", "amplitude", msg.data)

    def _subscription_name(self, relative: str) -> str:
        ns = self.get_namespace().rstrip("/")
        return f"{ns}/{relative}"

    def _on_stop(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        self.cmd_vel.halt()   # the stop service wins over a running cmd_vel drive
        self.ctrl.stop()
        response.success = True
        response.message = "stopping: swing ramps to zero, holding the stance pose"
        self.get_logger().info(response.message)
        return response

    def _on_start(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        self.ctrl.start()
        response.success = True
        response.message = f"starting: swing ramps back to amplitude {self.ctrl.amplitude:g} ({self.ctrl.gait})"
        self.get_logger().info(response.message)
        return response

    # ----------------------------------------------------------------------------------------- parameters
    def _describe_runtime_parameters(self) -> None:
        """What `ros2 param describe` shows for the settable parameters: meaning and allowed values."""
        (flo, fhi), (alo, ahi), (rlo, rhi) = self.frequency_range_hz, self.amplitude_range, self.rate_range_hz
        texts = {
            "gait": ("gait pattern (topic cpg/gait); auto: cmd_vel's speed picks it",
                     f"one of {gait_choices(self.ctrl.gait_names, self.cmd_vel.steered.steering)}"),
            "frequency_hz": ("gait cycle frequency, Hz (topic cpg/frequency)",
                             f"a finite number in [{flo:g}, {fhi:g}]"),
            "amplitude": ("swing scale, 1.0 = nominal (topic cpg/amplitude)", f"a finite number in [{alo:g}, {ahi:g}]"),
            "rate_hz": ("joint_targets publish rate, Hz", f"a finite number in [{rlo:g}, {rhi:g}]"),
            **self.sensory.descriptions(),
        }
        for name, (description, constraints) in texts.items():
            self.set_descriptor(name, ParameterDescriptor(
                dynamic_typing=True, description=description, additional_constraints=constraints))

    def _validate_parameters(self, parameters: list[Parameter]) -> SetParametersResult:
        if self._syncing:
            return SetParametersResult(successful=True)
        for q in parameters:
            try:
                self.cmd_vel.guard(q.name, self._check(q.name, q.value))
            except CpgConfigError as exc:
                self._reject(f"parameter {q.name}", exc)
                return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters: list[Parameter]) -> None:
        if self._syncing:
            return
        for q in parameters:
            try:
                self._apply(q.name, q.value)
            except CpgConfigError as exc:   # validated already; kept so a controller refusal is never silent
                self._reject(f"parameter {q.name}", exc)
        self._sync_parameters()

    def _write_parameters(self, parameters: list[Parameter]) -> None:
        if not parameters:
            return
        self._syncing = True
        try:
            self.set_parameters(parameters)
        finally:
            self._syncing = False

    def _sync_parameters(self) -> None:
        """Make gait / frequency_hz / amplitude show what the controller runs, whichever way it was set."""
        in_force = {"gait": AUTO if self.cmd_vel.steered.auto_gait else self.ctrl.gait,
                    "frequency_hz": float(self.ctrl.frequency_hz),
                    "amplitude": float(self.ctrl.amplitude), "rate_hz": float(self.rate_hz)}
        changed = [Parameter(n, value=v) for n, v in in_force.items() if self.get_parameter_or(n).value != v]
        self._write_parameters(changed)

    # ---------------------------------------------------------------------------------------- diagnostics
    def _on_diagnostics(self) -> None:
        stats = self._rate.summary()
        level, problems = OK, []
        if stats.rate_hz < 0.95 * self.rate_hz:
            level = WARN
            problems.append(f"rate {stats.rate_hz:.1f} Hz below {self.rate_hz:g} Hz")
        if self.rejections.take_report() and self.rejections.last is not None:
            level = WARN
            problems.append(f"rejected {self.rejections.last.what}")
        if self.realtime.startswith("refused"):
            level = WARN
            problems.append(f"realtime scheduling {self.realtime}")
        drive_problems, drive_values = self.cmd_vel.diagnostics(self.get_clock().now().nanoseconds)
        if drive_problems:
            level = WARN
            problems.extend(drive_problems)
        feedback_problems, feedback_values = self.sensory.diagnostics()
        if feedback_problems:
            level = WARN
            problems.extend(feedback_problems)
        ctrl = self.ctrl
        limiter = ctrl.velocity_limiter
        limits = limiter.stats()
        window_ratio = limiter.reset_worst()
        window_ticks = limits.ticks - self._limiter_reported[0]
        window_limited = limits.limited_ticks - self._limiter_reported[1]
        self._limiter_reported = (limits.ticks, limits.limited_ticks)
        summary = (f"{ctrl.gait} {ctrl.frequency_hz:.3g} Hz amplitude {ctrl.amplitude:.3g}"
                   f"{'' if ctrl.running else ' (stopped)'}{' (transition)' if ctrl.transition_in_progress else ''}")
        if window_ratio > 1.0:   # informative, not a fault: the servos saturate (see limit_joint_velocity)
            summary += (f"; targets up to {window_ratio:.2f}x max_velocity"
                        f"{', slew-limited' if limiter.enforce else ' (not limited)'}")
        if problems:
            summary += "; " + "; ".join(problems)
        values = {
            "gait": ctrl.gait,
            "frequency_hz": f"{ctrl.frequency_hz:.6g}",
            "amplitude": f"{ctrl.amplitude:.6g}",
            "running": str(ctrl.running).lower(),
            "transition_in_progress": str(bool(ctrl.transition_in_progress)).lower(),
            "rate_hz_nominal": f"{self.rate_hz:g}",
            "rate_hz_achieved": f"{stats.rate_hz:.2f}",
            "jitter_p50_ms": f"{stats.jitter_p50_s * 1e3:.3f}",
            "jitter_p99_ms": f"{stats.jitter_p99_s * 1e3:.3f}",
            "jitter_max_ms": f"{stats.jitter_max_s * 1e3:.3f}",
            "ticks_in_window": str(stats.ticks),
            "steps_clamped_total": str(self._step_clock.clamped_steps),
            "joint_clamps_total": str(ctrl.clamp_count),
            # ticks in which a target asked for more than max_velocity (slowed down when velocity_limit is true),
            # and the largest commanded/limit ratio
            "velocity_limited_ticks_fraction": f"{window_limited / window_ticks if window_ticks else 0.0:.4f}",
            "velocity_limited_ticks_total": str(limits.limited_ticks),
            "velocity_limit": str(limiter.enforce).lower(),
            "velocity_ratio_max": f"{window_ratio:.3f}",
            "velocity_ratio_max_total": f"{limits.worst_ratio:.3f}",
            "use_sim_time": str(bool(self.get_parameter("use_sim_time").value)).lower(),
            "realtime_scheduling": self.realtime,
            "tick_cpu": ("executor timer (use_sim_time)" if self.tick_thread is None else
                         "any" if self.tick_thread.cpu == -1 else str(self.tick_thread.cpu)),
            **self.rejections.diagnostic_values(),
            **drive_values,
            **feedback_values,
        }
        # Built and sent outside the tick's lock, which reading the state above needs: the message's ~60 key-values
        # are 0.2 ms of this callback's 0.5 ms here (more when descheduled), time the loop can go on ticking.
        with self.tick_thread.lock.released() if self.tick_thread is not None else nullcontext():
            status = diagnostic_status(f"{self.get_fully_qualified_name()}: CPG", self.profile_name, level, summary,
                                       values)
            self._diag_pub.publish(diagnostic_array(self.get_clock().now().to_msg(), status))


def main(args: Optional[list[str]] = None) -> int:
    return run_node(NODE_NAME, CpgNode, args=args)


if __name__ == "__main__":
    sys.exit(main())
