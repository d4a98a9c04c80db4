"""`sim_node`: the PyBullet AIBO driven by joint targets over ROS 2.

Interfaces (all names relative, so they can be remapped):
- subscribes `joint_targets` (sensor_msgs/JointState), matched BY NAME. Joints not named keep their target; unknown
  names are ignored and warned about (a new name at most once per reject_log_period_s; the first 16 are shown on
  /diagnostics, the rest counted); a message with names/positions of different lengths, a duplicate name,
  or a NaN/inf position is rejected as a whole (throttled log, counted) and the previous targets are kept. Targets
  beyond the joint limits are clamped by the simulator (counted).
- publishes `joint_states` (sensor_msgs/JointState: measured position, velocity, effort), `odom`
  (nav_msgs/Odometry of the trunk: pose in `odom`, twist in `base_link`, REP 105), `foot_contacts`
  (sensor_msgs/JointState, see sim_bridge.ros_messages), `imu` (sensor_msgs/Imu of the trunk in `base_link`, with
  configurable noise and bias, see sim_bridge.imu), `/diagnostics` (diagnostic_msgs/DiagnosticArray) and, with
  `sim_time:=true`, `/clock` (rosgraph_msgs/Clock). With `debug_latency:=true` also `~/apply_latency`
  (std_msgs/Float64MultiArray: [stamp_to_apply_s, receive_to_apply_s, sim_time_s] per applied target message).
- service `reset` (std_srvs/Trigger): robot back at the start pose, targets = start pose. Simulated time keeps
  running forward (a clock must never jump back).

Timing: a dedicated physics thread steps the simulation in fixed steps paced against the wall clock
(sim_bridge.ros_pacing); ROS callbacks run in the executor (main thread) and only hand validated targets over.
The newest targets are applied right before the next physics step, which arriving targets may pull forward by
up to one step (the simulation is then at most one step ahead of the wall clock); "applied" = handed to the engine
(set_targets) before the step that first uses them, and the node measures receive->applied and header
stamp->applied for every target message. The watchdog works in simulated time.
"""
from __future__ import annotations

import math
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any, Optional

import numpy as np
import rclpy
from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import InvalidParameterTypeException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

from cpg_core.config import load_node_parameters, load_yaml
from cpg_core.errors import CpgConfigError, quote
from cpg_core.stop_request import StopRequest
from cpg_core.profile import load_robot_profile

from . import ros_messages
from .ros_diagnostics import LatencyWindow, SimCounters, sim_status
from .imu import ImuModel, ImuNoise
from .ros_pacing import StepPacer
from .ros_targets import TargetMerger, TargetRejected

NODE_NAME = "sim_node"
DEFAULTS_FILE = "sim_node.yaml"

DESCRIPTIONS = {
    "profile": "robot profile name or path (joint names, order, limits)",
    "physics_config": "PyBullet model settings file (sim_bridge.physics)",
    "gui": "open the PyBullet window (false: headless DIRECT)",
    "sim_time": "run on simulated time published on /clock (false: wall-paced real time)",
    "real_time_factor": "sim seconds per wall second with sim_time (0 = as fast as possible)",
    "state_rate_hz": "joint_states/odom/foot_contacts rate in sim time",
    "clock_rate_hz": "/clock updates per simulated second (sim_time only)",
    "diagnostics_rate_hz": "/diagnostics rate (wall clock)",
    "watchdog_timeout_s": "no targets for this long (sim time) -> stale, hold the last targets",
    "max_lag_s": "drop the step backlog when further behind the wall clock than this",
    "odom_frame_id": "odom header frame",
    "base_frame_id": "odom child frame (the trunk)",
    "reject_log_period_s": "minimum period between log lines for one kind of rejected message",
    "debug_latency": "publish ~/apply_latency for each applied target message",
    "imu_orientation_noise_rad": "imu orientation noise (std dev per axis, rad)",
    "imu_gyro_noise_rad_s": "imu angular velocity noise (std dev, rad/s)",
    "imu_gyro_bias_z_rad_s": "imu yaw-rate bias (rad/s); the orientation's yaw drifts at this rate",
    "imu_accel_noise_mps2": "imu linear acceleration noise (std dev, m/s^2)",
    "imu_accel_bias_mps2": "imu linear acceleration bias on every axis (m/s^2)",
    "imu_seed": "seed of the imu noise",
}


def parameter_defaults() -> dict[str, Any]:
    """The node's parameter defaults, from config/sim_node.yaml."""
    params = load_node_parameters(DEFAULTS_FILE, NODE_NAME)
    unknown = sorted(set(params) - set(DESCRIPTIONS))
    if unknown:
        raise CpgConfigError(f"{DEFAULTS_FILE} parameter", unknown[0], f"one of {sorted(DESCRIPTIONS)}")
    return params


@dataclass
class _Pending:
    """Validated targets waiting for the next physics step."""
    positions: np.ndarray
    received_mono_ns: int
    stamp_ns: int          # header stamp in the node's time base (0 = not stamped)


class SimNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p = self._declare_parameters(parameter_defaults())
        self._validate(p)
        self.params = p
        # Imported here so a bad parameter is reported before PyBullet starts.
        from .physics import AiboSim

        self.profile = load_robot_profile(p["profile"])
        self.sim = AiboSim(profile=p["profile"], config=p["physics_config"], gui=p["gui"])
        try:
            self._start(p)
        except BaseException:   # any start-up failure: disconnect PyBullet, whatever step failed
            self.sim.close()
            raise

    def _start(self, p: dict[str, Any]) -> None:
        """Everything after the simulator exists: rates, interfaces, the physics thread."""
        self.dt = float(self.sim.dt)
        self.publish_every = self._steps_per("state_rate_hz", p["state_rate_hz"])
        self.clock_every = self._steps_per("clock_rate_hz", p["clock_rate_hz"]) if p["sim_time"] else 0
        self.dt_ns = int(round(self.dt * 1e9))
        self.joint_names = tuple(self.sim.joint_names)
        self.foot_names = tuple(f"{leg.lower()}_foot" for leg in self.profile.legs)
        self.sim_time_mode = bool(p["sim_time"])
        rtf = float(p["real_time_factor"]) if self.sim_time_mode else 1.0
        self.pacer = StepPacer(self.dt, rtf, p["max_lag_s"], batch_steps=self.publish_every)

        # In real time the stamps are the system clock's, even if someone sets use_sim_time on the clock source.
        self._system_clock = Clock(clock_type=ClockType.SYSTEM_TIME)
        if self.get_parameter("use_sim_time").value:
            self.get_logger().warning("use_sim_time is ignored: sim_node is the clock source "
                                      "(set sim_time:=true to publish /clock)")
        self.merger = TargetMerger(self.joint_names)
        self.counters = SimCounters()
        self.receive_to_apply = LatencyWindow()
        self.stamp_to_apply = LatencyWindow()
        self._sim_lock = threading.Lock()          # PyBullet is used by the physics thread and the reset service
        self._pending_lock = threading.Lock()
        self._pending: Optional[_Pending] = None
        self._steps = 0                            # physics steps since start: sim time = steps * dt (monotonic)
        self._last_target_step: Optional[int] = None
        self._stale_logged = False
        self._reject_log_at: dict[str, float] = {}
        self._reject_suppressed: dict[str, int] = {}
        self._stop = threading.Event()
        self._wake = threading.Event()             # set when targets arrive: the physics thread stops waiting
        self.failed: Optional[BaseException] = None

        with self._sim_lock:
            self.sim.reset()                                  # start pose, settled; its targets hold that pose
            self._commanded = np.array(self.sim.targets, dtype=float)   # latest accepted targets (executor thread)

        self.pub_states = self.create_publisher(JointState, "joint_states", 10)
        self.pub_odom = self.create_publisher(Odometry, "odom", 10)
        self.pub_contacts = self.create_publisher(JointState, "foot_contacts", 10)
        self.pub_imu = self.create_publisher(Imu, "imu", 10)
        self.imu_model = ImuModel(ImuNoise(p["imu_orientation_noise_rad"], p["imu_gyro_noise_rad_s"],
                                           p["imu_gyro_bias_z_rad_s"], p["imu_accel_noise_mps2"],
                                           p["imu_accel_bias_mps2"], p["imu_seed"]), float(load_yaml(p["physics_config"])["physics"]["gravity"]))
        self._imu_covariances = self.imu_model.noise.covariances()
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_clock = self.create_publisher(ClockMsg, "/clock", 10) if self.sim_time_mode else None
        self.pub_latency = (self.create_publisher(Float64MultiArray, "~/apply_latency", 100)
                            if p["debug_latency"] else None)
        self.create_subscription(JointState, "joint_targets", self._on_targets, 10)
        self.create_service(Trigger, "reset", self._on_reset)
        # Diagnostics on the steady clock: 1 Hz of wall time whatever the simulation's pace.
        self._diag_wall = (time.monotonic(), 0)
        self.create_timer(1.0 / p["diagnostics_rate_hz"], self._publish_diagnostics,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))

        # The executor and the physics thread share the GIL: hand it over within 0.1 ms (default 5 ms) so neither
        # a target's callback nor the step that applies it waits behind the other thread's Python work.
        sys.setswitchinterval(min(sys.getswitchinterval(), 0.0001))
        self._thread = threading.Thread(target=self._physics_loop, name="physics", daemon=True)
        self._thread.start()
        mode = (f"simulated time on /clock, real_time_factor {rtf:g}" if self.sim_time_mode
                else "real time (wall-paced)")
        self.get_logger().info(
            f"sim_node ready: {len(self.joint_names)} joints, physics {1.0 / self.dt:g} Hz, "
            f"states {1.0 / (self.publish_every * self.dt):g} Hz, {mode}, "
            f"{'GUI' if p['gui'] else 'headless'}")

    # ----------------------------------------------------------------------------------------------- parameters
    def _declare_parameters(self, defaults: dict[str, Any]) -> dict[str, Any]:
        values = {}
        for name, default in defaults.items():
            is_float = isinstance(default, float)
            # Floats accept an integer on the command line (state_rate_hz:=100); checked and converted below.
            desc = ParameterDescriptor(description=DESCRIPTIONS[name], read_only=True, dynamic_typing=is_float)
            try:
                value = self.declare_parameter(name, default, desc).value
            except InvalidParameterTypeException as exc:
                raise CpgConfigError(name, str(exc), f"a {type(default).__name__}") from None
            if is_float:
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise CpgConfigError(name, value, "a number")
                value = float(value)
            elif type(value) is not type(default):
                raise CpgConfigError(name, value, f"a {type(default).__name__}")
            values[name] = value
        return values

    @staticmethod
    def _validate(p: dict[str, Any]) -> None:
        for name in ("state_rate_hz", "clock_rate_hz", "diagnostics_rate_hz", "watchdog_timeout_s", "max_lag_s",
                     "reject_log_period_s"):
            if not (math.isfinite(p[name]) and p[name] > 0):
                raise CpgConfigError(name, p[name], "a finite number > 0")
        rtf = p["real_time_factor"]
        if not (math.isfinite(rtf) and rtf >= 0):
            raise CpgConfigError("real_time_factor", rtf, "a finite number >= 0 (0 = as fast as possible)")
        if not p["sim_time"] and rtf != 1.0:
            raise CpgConfigError("real_time_factor", rtf, "1.0 in real-time mode (set sim_time:=true to change it)")

    def _steps_per(self, name: str, rate_hz: float) -> int:
        steps = int(round(1.0 / (rate_hz * self.dt)))
        if steps < 1 or abs(1.0 / (steps * self.dt) - rate_hz) > 0.01 * rate_hz:
            raise CpgConfigError(name, rate_hz, f"the physics rate {1.0 / self.dt:g} Hz divided by a whole number")
        return steps

    # --------------------------------------------------------------------------------------- executor callbacks
    def _on_targets(self, msg: JointState) -> None:
        received = time.monotonic_ns()
        try:
            update = self.merger.merge(self._commanded, msg.name, msg.position)
        except TargetRejected as exc:
            self.counters.rejected[exc.kind] = self.counters.rejected.get(exc.kind, 0) + 1
            self._log_rejected(exc)
            return
        for name in update.unknown_names:
            if self.counters.note_unknown(name):   # a new name: one throttled line (a flood of names: one a period)
                self._log_throttled("unknown_name", f"joint_targets names unknown joint {quote(name)}: ignored "
                                                    f"(known: {', '.join(self.joint_names)})")
        if update.updated == 0:
            return
        self._commanded = update.positions
        self.counters.targets_received += 1
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        with self._pending_lock:
            self._pending = _Pending(update.positions, received, stamp_ns)
        self._wake.set()

    def _log_rejected(self, exc: TargetRejected) -> None:
        self._log_throttled(exc.kind, f"rejected joint_targets: {exc.reason}; keeping the previous targets",
                            error=True)

    def _log_throttled(self, kind: str, text: str, error: bool = False) -> None:
        """At most one line of each kind per reject_log_period_s; the next one says how many were not logged."""
        now = time.monotonic()
        last = self._reject_log_at.get(kind)
        if last is not None and now - last < self.params["reject_log_period_s"]:
            self._reject_suppressed[kind] = self._reject_suppressed.get(kind, 0) + 1
            return
        more = self._reject_suppressed.pop(kind, 0)
        self._reject_log_at[kind] = now
        text += f" ({more} more like it since the last report)" if more else ""
        if error:     # one call site per severity: rclpy refuses a call site whose severity changes
            self.get_logger().error(text)
        else:
            self.get_logger().warning(text)

    def _on_reset(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        try:
            with self._sim_lock:
                self.sim.reset()
                self._commanded = np.array(self.sim.targets, dtype=float)
                self.imu_model.reset()
                with self._pending_lock:
                    self._pending = None
        except Exception as exc:  # report, don't crash the node
            response.success, response.message = False, f"reset failed: {exc}"
            self.get_logger().error(response.message)
            return response
        self.counters.resets += 1
        response.success, response.message = True, "robot at the start pose; targets reset to the start pose"
        self.get_logger().info(response.message)
        return response

    def _publish_diagnostics(self) -> None:
        now, steps = time.monotonic(), self._steps
        then, steps_then = self._diag_wall
        self._diag_wall = (now, steps)
        rtf = (steps - steps_then) * self.dt / (now - then) if now > then and steps_then > 0 else None
        since = self._since_target_s(steps)
        status = sim_status(
            "sim_bridge: simulation", f"pybullet:{self.profile.name}", self.counters,
            stale=self._is_stale(steps), since_target_s=since, sim_time_s=steps * self.dt, dt=self.dt,
            rtf_target=self.pacer.real_time_factor, rtf_measured=rtf, lag_resets=self.pacer.lag_resets,
            receive_to_apply=self.receive_to_apply.drain(), stamp_to_apply=self.stamp_to_apply.drain())
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self._stamp(steps)
        self.pub_diag.publish(msg)

    # ------------------------------------------------------------------------------------------ physics thread
    def _since_target_s(self, steps: int) -> Optional[float]:
        last = self._last_target_step
        return None if last is None else (steps - last) * self.dt

    def _is_stale(self, steps: int) -> bool:
        since = self._since_target_s(steps)
        return since is None or since > self.params["watchdog_timeout_s"]

    def _stamp(self, steps: int) -> TimeMsg:
        if self.sim_time_mode:
            ns = steps * self.dt_ns
            return TimeMsg(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
        return self._system_clock.now().to_msg()

    def _apply_pending(self) -> Optional[tuple[_Pending, int, int, int]]:
        """Hand the newest targets to the physics engine (sim lock held, right before a step).

        Returns (pending, clamped joints, applied monotonic ns, applied system ns), or None if nothing was waiting;
        the bookkeeping (`_record_applied`) happens after the step, outside the lock.
        """
        with self._pending_lock:
            pending, self._pending = self._pending, None
        if pending is None:
            return None
        clamped = int(self.sim.set_targets(pending.positions))
        return pending, clamped, time.monotonic_ns(), time.time_ns()

    def _record_applied(self, applied: tuple[_Pending, int, int, int], step: int) -> None:
        """Counters, watchdog and latency of targets applied before physics step number `step`."""
        pending, clamped, applied_mono, applied_wall = applied
        self.counters.targets_applied += 1
        self.counters.clamped_last = clamped
        self.counters.clamped_total += clamped
        if self._last_target_step is not None and self._is_stale(step):
            self.get_logger().info("joint_targets resumed")
        self._stale_logged = False
        self._last_target_step = step
        receive_s = (applied_mono - pending.received_mono_ns) * 1e-9
        now_ns = step * self.dt_ns if self.sim_time_mode else applied_wall
        stamp_s = (now_ns - pending.stamp_ns) * 1e-9 if pending.stamp_ns else float("nan")
        self.receive_to_apply.add(receive_s)
        if pending.stamp_ns:
            self.stamp_to_apply.add(stamp_s)
        if self.pub_latency is not None:
            self.pub_latency.publish(Float64MultiArray(data=[stamp_s, receive_s, step * self.dt]))

    def _publish_states(self) -> None:
        with self._sim_lock:
            pos, vel, eff = self.sim.joint_states()
            xyz, quat = self.sim.base_pose()
            v, w = self.sim.base_velocity()
            contacts, forces = self.sim.foot_contacts()
        stamp = self._stamp(self._steps)
        self.pub_states.publish(ros_messages.joint_state(stamp, self.joint_names, np.asarray(pos),
                                                         np.asarray(vel), np.asarray(eff)))
        self.pub_odom.publish(ros_messages.odometry(stamp, self.params["odom_frame_id"],
                                                    self.params["base_frame_id"], xyz, quat, v, w))
        self.pub_contacts.publish(ros_messages.foot_contacts(stamp, self.foot_names, contacts, forces))
        q_imu, w_imu, a_imu = self.imu_model.sample(self._steps * self.dt, quat, v, w)
        self.pub_imu.publish(ros_messages.imu(stamp, self.params["base_frame_id"], q_imu, w_imu, a_imu,
                                              self._imu_covariances))
        if self._last_target_step is not None and not self._stale_logged and self._is_stale(self._steps):
            self._stale_logged = True
            self.get_logger().warning(f"no joint_targets for {self.params['watchdog_timeout_s']:g} s: "
                                      "holding the last targets")

    def _physics_loop(self) -> None:
        try:
            self.pacer.start(time.monotonic(), self._steps)
            while not self._stop.is_set():
                self._wake.clear()
                now = time.monotonic()
                eager = self._pending is not None      # fresh targets: run the next step now if it is near
                due = self.pacer.steps_due(now, self._steps, eager)
                if due == 0:
                    # Woken early by a target callback; short slices keep the stop flag responsive.
                    self._wake.wait(min(self.pacer.wait_s(now, self._steps, eager), 0.002))
                    continue
                for _ in range(due):
                    with self._sim_lock:
                        applied = self._apply_pending()
                        self.sim.step()
                        self._steps += 1
                    if applied is not None:
                        self._record_applied(applied, self._steps - 1)
                    if self._steps % self.publish_every == 0:
                        self._publish_states()
                    if self.clock_every and self._steps % self.clock_every == 0:
                        self.pub_clock.publish(ClockMsg(clock=self._stamp(self._steps)))
                if not self.pacer.paced:
                    time.sleep(0)  # unpaced: let the executor thread take new targets between batches
        except Exception as exc:  # noqa: BLE001 - reported, then the node shuts down
            if self._stop.is_set() or not self.context.ok():
                return  # shutting down: publishers may already be gone
            self.failed = exc
            self.get_logger().fatal(f"physics loop failed: {exc!r}; shutting down")
            self.context.try_shutdown()

    def close(self) -> None:
        """Stop the physics thread and disconnect PyBullet (idempotent)."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5.0)
        with self._sim_lock:
            if self.sim is not None:
                self.sim.close()
                self.sim = None


def main(args: Optional[list[str]] = None) -> int:
    stop = StopRequest()
    stop.install()            # before rclpy.init, so rclpy's handler chains to it
    rclpy.init(args=args)
    stop.rclpy_ready()
    node: Optional[SimNode] = None
    code = 0
    try:
        # The executor exists before the node announces itself: a signal right after "ready" must not
        # interrupt the executor's construction (as in cpg_node).
        executor = SingleThreadedExecutor()
        node = SimNode()
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except CpgConfigError as exc:          # a bad parameter or config file: say which, no traceback
        rclpy.logging.get_logger(NODE_NAME).error(str(exc))
        code = 2
    except RuntimeError as exc:
        # Ctrl-C / SIGTERM shut the context down while a callback was running (rclpy then raises from inside
        # spin): that is the requested shutdown. Otherwise, e.g. PyBullet cannot open its GUI (no display).
        if not stop.expected(rclpy.ok()):
            rclpy.logging.get_logger(NODE_NAME).error(f"cannot start the simulator: {exc}")
            code = 1
    except Exception:
        if not stop.expected(rclpy.ok()):  # otherwise a bug
            raise
    finally:
        if node is not None:
            node.close()
            if node.failed is not None:
                code = 1
            node.destroy_node()
        rclpy.try_shutdown()
        stop.finished()
    return code


if __name__ == "__main__":
    raise SystemExit(main())
