"""`sim_node`: the PyBullet AIBO driven by joint targets over ROS 2.

Interfaces (all names relative, so they can be remapped):
- subscribes `joint_targets` (sensor_msgs/JointState) under the bridges' one contract
  (cpg_node_kit.joint_targets, the same as aibo_node's): matched BY NAME, joints not named keep their target,
  unknown names ignored and warned about once (the first 16 shown on /diagnostics, the rest counted), a message
  with names/positions/velocities of different lengths, a duplicate name or a NaN/inf value rejected as a whole
  (throttled log, counted) with the previous targets kept; targets beyond the joint limits clamped (counted).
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

from cpg_node_kit.stop import STOP

STOP.install()   # before the slow imports: a Ctrl-C from here on is a clean stop (cpg_node_kit.stop)

import sys  # noqa: E402
import threading  # noqa: E402
import time  # noqa: E402
from collections import deque  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from typing import Any, Optional  # noqa: E402

import numpy as np  # noqa: E402
from builtin_interfaces.msg import Time as TimeMsg  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from geometry_msgs.msg import Wrench  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from rclpy.clock import Clock, ClockType  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rosgraph_msgs.msg import Clock as ClockMsg  # noqa: E402
from sensor_msgs.msg import Imu, JointState  # noqa: E402
from std_msgs.msg import Float64MultiArray  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from cpg_core.config import load_yaml  # noqa: E402
from cpg_core.errors import CpgConfigError, finite  # noqa: E402
from cpg_core.profile import load_robot_profile  # noqa: E402
from cpg_node_kit.diagnostics import diagnostic_array  # noqa: E402
from cpg_node_kit.joint_targets import JointTargetContract  # noqa: E402
from cpg_node_kit.joint_targets import receive as receive_targets  # noqa: E402
from cpg_node_kit.main import run_node  # noqa: E402
from cpg_node_kit.parameters import declare_parameters  # noqa: E402
from cpg_node_kit.rejections import RejectionLog  # noqa: E402
from cpg_node_kit.stats import SampleWindow  # noqa: E402

from . import ros_messages  # noqa: E402
from .imu import ImuModel, ImuNoise  # noqa: E402
from .ros_diagnostics import SimCounters, sim_status  # noqa: E402
from .ros_pacing import StepPacer  # noqa: E402

NODE_NAME = "sim_node"
PARAMS_FILE = "sim_node.yaml"

@dataclass
class _Pending:
    """Validated targets waiting for the next physics step."""
    positions: np.ndarray
    received_mono_ns: int
    stamp_ns: int          # header stamp in the node's time base (0 = not stamped)


class SimNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p = declare_parameters(self, PARAMS_FILE)
        self._validate(p)
        self.params = p
        # Imported here so a bad parameter is reported before PyBullet starts.
        from .disturbances import terrain_from_parameters
        from .physics import AiboSim

        self.profile = load_robot_profile(p["profile"])
        terrain = terrain_from_parameters(p, load_yaml(p["physics_config"]))
        self.sim = AiboSim(profile=p["profile"], config=p["physics_config"], gui=p["gui"], terrain=terrain)
        self._sim_closed = False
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
        self.rtf_window_s = finite("real_time_window_s", p["real_time_window_s"], 0.0,
                                   allowed="a window > 0 s of wall time", lo_open=True)
        self.behind_below = finite("warn_real_time_factor_below", p["warn_real_time_factor_below"], 0.0, 1.0,
                                   allowed="a real-time factor within [0, 1] (0: never warn)")
        rtf = float(p["real_time_factor"]) if self.sim_time_mode else 1.0
        self.pacer = StepPacer(self.dt, rtf, p["max_lag_s"], batch_steps=self.publish_every)

        # In real time the stamps are the system clock's, even if someone sets use_sim_time on the clock source.
        self._system_clock = Clock(clock_type=ClockType.SYSTEM_TIME)
        if self.get_parameter("use_sim_time").value:
            self.get_logger().warning("use_sim_time is ignored: sim_node is the clock source "
                                      "(set sim_time:=true to publish /clock)")
        self.contract = JointTargetContract.for_profile(self.profile)
        self.rejections = RejectionLog(self.get_logger(), p["reject_log_period_s"])
        self.warnings = RejectionLog(self.get_logger(), p["reject_log_period_s"], prefix="")   # unknown names, clamps
        self.counters = SimCounters()
        self.receive_to_apply = SampleWindow()
        self.stamp_to_apply = SampleWindow()
        self._sim_lock = threading.Lock()          # PyBullet is used by the physics thread and the reset service
        self._pending_lock = threading.Lock()
        self._pending: Optional[_Pending] = None
        self._steps = 0                            # physics steps since start: sim time = steps * dt (monotonic)
        self._last_target_step: Optional[int] = None
        self._stale_logged = False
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
        self.create_subscription(Wrench, "push", self._on_push, 10)
        self.imu_model = ImuModel(ImuNoise(p["imu_orientation_noise_rad"], p["imu_gyro_noise_rad_s"],
                                           p["imu_gyro_bias_z_rad_s"], p["imu_accel_noise_mps2"],
                                           p["imu_accel_bias_mps2"], p["imu_seed"]),
                                  float(load_yaml(p["physics_config"])["physics"]["gravity"]))
        self._imu_covariances = self.imu_model.noise.covariances()
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_clock = self.create_publisher(ClockMsg, "/clock", 10) if self.sim_time_mode else None
        self.pub_latency = (self.create_publisher(Float64MultiArray, "~/apply_latency", 100)
                            if p["debug_latency"] else None)
        self.create_subscription(JointState, "joint_targets", self._on_targets, 10)
        self.create_service(Trigger, "reset", self._on_reset)
        # Diagnostics on the steady clock: 1 Hz of wall time whatever the simulation's pace.
        # (wall, steps) at each diagnostics tick: the last period's real-time factor and the window's
        self._rtf_history: deque[tuple[float, int]] = deque([(time.monotonic(), 0)])
        self.create_timer(p["diagnostics_period_s"], self._publish_diagnostics,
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
    def _on_push(self, msg: Wrench) -> None:
        """A push on the trunk (trunk frame, N and N m) for push_duration_s of simulated time."""
        f, t = msg.force, msg.torque
        try:
            with self._sim_lock:
                self.sim.push((f.x, f.y, f.z), self.params["push_duration_s"], (t.x, t.y, t.z))
        except CpgConfigError as exc:
            self.rejections.reject(exc.parameter, str(exc), what="push message", consequence="no push")
            return
        self.get_logger().info(f"push: force {[f.x, f.y, f.z]} N, torque {[t.x, t.y, t.z]} N m for "
                               f"{self.params['push_duration_s']:g} s")

    @staticmethod
    def _validate(p: dict[str, Any]) -> None:
        for name in ("state_rate_hz", "clock_rate_hz", "diagnostics_period_s", "watchdog_timeout_s", "max_lag_s",
                     "reject_log_period_s"):
            finite(name, p[name], 0.0, lo_open=True)
        finite("push_duration_s", p["push_duration_s"], 0.0, 10.0, lo_open=True, unit="s")
        rtf = finite("real_time_factor", p["real_time_factor"], 0.0,
                     allowed="a finite number >= 0 (0 = as fast as possible)")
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
        update = receive_targets(self.contract, self._commanded, msg, self.rejections, self.warnings)
        if update is None or not update.named:
            return
        self._commanded = update.positions
        self.counters.targets_received += 1
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        with self._pending_lock:
            self._pending = _Pending(update.positions, received, stamp_ns)
        self._wake.set()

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
        then, steps_then = self._rtf_history[-1]
        rtf = (steps - steps_then) * self.dt / (now - then) if now > then and steps_then > 0 else None
        sustained = self._sustained_rtf(now, steps)
        since = self._since_target_s(steps)
        status = sim_status(
            "sim_bridge: simulation", f"pybullet:{self.profile.name}", self.counters, self.contract, self.rejections,
            stale=self._is_stale(steps), since_target_s=since, sim_time_s=steps * self.dt, dt=self.dt,
            rtf_target=self.pacer.real_time_factor, rtf_measured=rtf, lag_resets=self.pacer.lag_resets,
            receive_to_apply=self.receive_to_apply.drain(), stamp_to_apply=self.stamp_to_apply.drain(),
            behind_below=None if self.sim_time_mode else self.behind_below, rtf_sustained=sustained)
        self.pub_diag.publish(diagnostic_array(self._stamp(steps), status))

    def _sustained_rtf(self, now: float, steps: int) -> Optional[float]:
        """Real-time factor over the last ``real_time_window_s`` of wall time (None until that much has passed):
        a VM stall of tens of milliseconds must not read as a simulation that cannot keep up."""
        history = self._rtf_history
        history.append((now, steps))
        while len(history) > 2 and now - history[1][0] >= self.rtf_window_s:
            history.popleft()
        then, steps_then = history[0]
        if now - then < self.rtf_window_s or steps_then == 0:
            return None
        return (steps - steps_then) * self.dt / (now - then)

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

    def _apply_pending(self) -> Optional[tuple[_Pending, int, int]]:
        """Hand the newest targets to the physics engine (sim lock held, right before a step).

        Returns (pending, applied monotonic ns, applied system ns), or None if nothing was waiting;
        the bookkeeping (`_record_applied`) happens after the step, outside the lock.
        """
        with self._pending_lock:
            pending, self._pending = self._pending, None
        if pending is None:
            return None
        self.sim.apply_targets(pending.positions)   # checked and clamped by the contract
        return pending, time.monotonic_ns(), time.time_ns()

    def _record_applied(self, applied: tuple[_Pending, int, int], step: int) -> None:
        """Counters, watchdog and latency of targets applied before physics step number `step`."""
        pending, applied_mono, applied_wall = applied
        self.counters.targets_applied += 1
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
                    if self.pub_clock is not None and self._steps % self.clock_every == 0:
                        self.pub_clock.publish(ClockMsg(clock=self._stamp(self._steps)))
                if not self.pacer.paced:
                    time.sleep(0)  # unpaced: let the executor thread take new targets between batches
        except Exception as exc:  # noqa: BLE001 - reported, then the node shuts down
            if self._stop.is_set() or not self.context.ok():
                return  # shutting down: publishers may already be gone
            self.failed = exc
            self.get_logger().fatal(f"physics loop failed: {exc!r}; shutting down")
            self.context.try_shutdown()

    def destroy_node(self) -> None:
        self.close()
        super().destroy_node()

    def close(self) -> None:
        """Stop the physics thread and disconnect PyBullet (idempotent)."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5.0)
        with self._sim_lock:
            if not self._sim_closed:
                self._sim_closed = True
                self.sim.close()


def main(args: Optional[list[str]] = None) -> int:
    # RuntimeError: PyBullet cannot start (e.g. no display for the GUI)
    return run_node(NODE_NAME, SimNode, args=args, startup_errors=(RuntimeError,))


if __name__ == "__main__":
    raise SystemExit(main())
