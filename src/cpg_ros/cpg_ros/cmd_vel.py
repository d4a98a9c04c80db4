"""cmd_vel for cpg_node: velocity commands and heading feedback in, cpg_core.steering drives the controller.

Owned by CpgNode (one instance); every number comes from the node's parameters (config/cpg_node.yaml) and
config/steering.yaml. Interfaces (relative names):
- ``cmd_vel``: geometry_msgs/Twist (``cmd_vel_stamped: true``: TwistStamped). linear.x forward m/s, angular.z
  yaw rate rad/s (REP 103, positive turns left); any other non-zero, NaN/inf or out-of-range component rejects
  the whole message with a reason (motion unchanged). All-zero: ramp to the stance pose.
- feedback (``feedback``): ``imu`` (sensor_msgs/Imu: orientation -> yaw, angular_velocity.z; a field whose
  covariance[0] is -1 is "not provided", REP 145) or ``odom`` (nav_msgs/Odometry: pose yaw, twist angular.z), or
  ``none``. No fresh message within ``feedback_timeout_s``: open loop, and /diagnostics says so.
- No cmd_vel for ``cmd_vel_timeout_s`` while driving: ramp to the stance pose (as diff_drive_controller/CHAMP).
- ``gait: auto`` (cpg_core.auto_gait): each tick of a drive picks the gait by the commanded speed.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Optional

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Imu

from cpg_core import CpgConfigError
from cpg_core.auto_gait import AUTO
from cpg_core.errors import finite
from cpg_core.steering import SteeredController, Steering, YawFeedback
from cpg_node_kit.polled_inputs import PolledInputs

FEEDBACK_SOURCES = ("imu", "odom", "none")


def yaw_of(q: Any) -> float:
    """Heading (rotation about world z) of a geometry_msgs/Quaternion."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class CmdVelInput:
    """cmd_vel subscription, heading feedback, timeout and the diagnostics of the drive."""

    def __init__(self, node: Node, ctrl: Any, params: dict[str, Any], steering: Steering,
                 reject: Callable[[str, Exception], None], sensors: PolledInputs) -> None:
        self.node, self.ctrl, self._reject = node, ctrl, reject
        self.timeout_s = _positive("cmd_vel_timeout_s", params["cmd_vel_timeout_s"])
        self.feedback_timeout_s = _positive("feedback_timeout_s", params["feedback_timeout_s"])
        self.feedback_source = str(params["feedback"])
        if self.feedback_source not in FEEDBACK_SOURCES:
            raise CpgConfigError("feedback", self.feedback_source, f"one of {list(FEEDBACK_SOURCES)}")
        self.steered = SteeredController(ctrl, steering)
        self.command: Optional[tuple[float, float]] = None     # (linear.x, angular.z) in force
        self._last_command_ns = 0
        self._feedback: Optional[YawFeedback] = None
        self._feedback_ns = 0
        self._feedback_note = f"no {self.feedback_source} message yet"
        self._imu_yaw: Optional[float] = None                   # yaw integrated from the rate (no orientation)
        self._imu_ns = 0
        self.timeouts = 0
        stamped = bool(params["cmd_vel_stamped"])
        self.topic = node.create_subscription(TwistStamped if stamped else Twist, "cmd_vel",
                                              self._on_twist_stamped if stamped else self._on_twist, 10)
        if self.feedback_source == "imu":   # read by the tick (sensors.poll), as sensory feedback's
            sensors.subscribe(Imu, "imu", self._on_imu, qos_profile_sensor_data)
        elif self.feedback_source == "odom":
            sensors.subscribe(Odometry, "odom", self._on_odom, qos_profile_sensor_data)

    # ------------------------------------------------------------------------------------------- inputs
    def _now_ns(self) -> int:
        return self.node.get_clock().now().nanoseconds

    def _on_twist_stamped(self, msg: TwistStamped) -> None:
        self._on_twist(msg.twist)

    def _on_twist(self, msg: Twist) -> None:
        lin, ang = msg.linear, msg.angular
        try:
            command = self.steered.check((lin.x, lin.y, lin.z), (ang.x, ang.y, ang.z))
        except CpgConfigError as exc:
            self._reject(f"{self.topic.topic_name} command", exc)
            return
        self.command = command
        self._last_command_ns = self._now_ns()

    def _set_feedback(self, yaw: float, rate: Optional[float]) -> None:
        self._feedback = YawFeedback(yaw, rate)
        self._feedback_ns = self._now_ns()

    def _on_odom(self, msg: Odometry) -> None:
        self._set_feedback(yaw_of(msg.pose.pose.orientation), msg.twist.twist.angular.z)

    def _on_imu(self, msg: Imu) -> None:
        has_orientation = msg.orientation_covariance[0] != -1.0
        has_rate = msg.angular_velocity_covariance[0] != -1.0
        rate = msg.angular_velocity.z if has_rate else None
        now = self._now_ns()
        if has_orientation:
            self._set_feedback(yaw_of(msg.orientation), rate)
        elif rate is not None:   # a gyro without orientation: integrate the rate for the heading
            dt = (now - self._imu_ns) * 1e-9 if self._imu_yaw is not None else 0.0
            self._imu_yaw = (self._imu_yaw or 0.0) + rate * min(max(dt, 0.0), self.feedback_timeout_s)
            self._imu_ns = now
            self._set_feedback(self._imu_yaw, rate)
        else:
            self._feedback_note = "imu provides neither orientation nor angular velocity (REP 145 covariance -1)"

    def feedback(self, now_ns: int) -> Optional[YawFeedback]:
        if self.feedback_source == "none" or self._feedback is None:
            return None
        if (now_ns - self._feedback_ns) * 1e-9 > self.feedback_timeout_s:
            self._feedback_note = f"no {self.feedback_source} message for {self.feedback_timeout_s:g} s"
            return None
        return self._feedback

    # ------------------------------------------------------------------------------------------- control
    @property
    def driving(self) -> bool:
        return self.steered.active

    def tick(self, dt: float, now_ns: int) -> None:
        """Before each controller step: apply the command in force, or stop it when it timed out."""
        if self.command is None:
            return
        if (now_ns - self._last_command_ns) * 1e-9 > self.timeout_s:
            self.command = None
            if self.steered.active:
                self.timeouts += 1
                self.node.get_logger().warning(
                    f"no cmd_vel for {self.timeout_s:g} s: stopping (ramp to the stance pose)")
            self.steered.halt()
            return
        if self.steered.drive(dt, *self.command, self.feedback(now_ns)) is None:
            self.command = None   # all-zero: stopped once; cpg/start may start the gait again

    def halt(self) -> None:
        """cpg/stop: the drive ends now; a new cmd_vel starts a new one."""
        self.command = None
        self.steered.halt()

    def guard(self, name: str, value: Any) -> None:
        """Commands that would fight a running drive are rejected with the reason (the drive wins)."""
        if not self.steered.active:
            return
        if name in ("frequency_hz", "amplitude"):
            raise CpgConfigError(name, value, "no frequency/amplitude command while cmd_vel drives (send an "
                                              "all-zero Twist or let cmd_vel time out first)")
        if name == "gait" and value != AUTO and not self.steered.steering.steerable(value):
            raise CpgConfigError("gait", value, "a steerable gait while cmd_vel drives "
                                                f"{sorted(self.steered.steering.config.gaits)}")

    # ------------------------------------------------------------------------------------------ reporting
    def diagnostics(self, now_ns: int) -> tuple[list[str], dict[str, str]]:
        """(problems, key-values) for /diagnostics."""
        out = self.steered.last
        fb = self.feedback(now_ns)
        if self.feedback_source == "none":
            loop = "open loop (feedback: none)"
        else:
            loop = "closed loop" if fb is not None else f"open loop: {self._feedback_note}"
        problems = []
        if self.driving and fb is None:
            problems.append(f"cmd_vel {loop}")
        if out is not None and out.speed_saturation:
            problems.append(f"cmd_vel saturated: {out.speed_saturation}")
        if out is not None and out.turn_saturated:
            problems.append("cmd_vel saturated: turn differential at its limit")
        v, w = self.command or (0.0, 0.0)
        heading_error = self.steered.steering.heading.error(fb.yaw_rad) if fb is not None else 0.0
        values = {
            "cmd_vel_driving": str(self.driving).lower(),
            "auto_gait": str(self.steered.auto_gait).lower(),   # gait: auto (the gait key says which one runs)
            "cmd_vel_linear_x": f"{v:.4g}",
            "cmd_vel_angular_z": f"{w:.4g}",
            "cmd_vel_timeouts_total": str(self.timeouts),
            "feedback": self.feedback_source,
            "feedback_state": loop,
            "speed_saturation": "" if out is None else out.speed_saturation,
            "turn_saturated": str(bool(out is not None and out.turn_saturated)).lower(),
            "stride": "" if out is None else f"{out.stride:.3f}",
            "turn_differential": "" if out is None else f"{out.differential:.3f}",
            "heading_error_deg": f"{math.degrees(heading_error):.2f}",
        }
        return problems, values


def _positive(name: str, value: Any) -> float:
    return finite(name, value, 0.0, lo_open=True, allowed="a finite number of seconds > 0")
