"""aibo_node: joint targets from ROS -> URBI 1 frames to an AIBO ERS-7; the robot's read-back -> joint_states.

Topics: subscribes `joint_targets` (sensor_msgs/JointState, radians, any subset of the profile's joints);
publishes `joint_states` (sensor_msgs/JointState, radians, from the robot's streamed read-back), `imu`
(sensor_msgs/Imu: the accelerometer) and `foot_contacts` (sensor_msgs/JointState: the paw switches), laid out as
sim_node's (see sensor_messages), and `/diagnostics` (diagnostic_msgs/DiagnosticArray: link state, frames,
errors, round-trip time, rejected sensor values).
Parameters and their defaults: config/aibo_node.yaml. The socket lives in `transport.UrbiLink`'s thread.
"""
from __future__ import annotations

from .stop_signals import STOP

STOP.install()   # before the slow imports below: see stop_signals

import math  # noqa: E402
import sys  # noqa: E402
from typing import Optional  # noqa: E402

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.exceptions import ParameterNotDeclaredException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import Imu, JointState

from cpg_core.errors import CpgConfigError, undeclared_parameter_reason
from cpg_core.profile import load_robot_profile

from . import sensor_messages
from .sensor_readback import SensorReadback
from .settings import node_defaults
from .transport import LinkConfig, UrbiLink
from .urbi import LocalProtocolError, UrbiEncoder
from .urbi.sensors import load_sensor_map

NODE_NAME = "aibo_node"
DEFAULTS_FILE = "aibo_node.yaml"


def _as(name: str, value, kind: type):
    """A parameter value converted to its default's type, or CpgConfigError naming it."""
    if kind is float and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if kind is int and isinstance(value, int) and not isinstance(value, bool):
        return value
    if kind in (bool, str) and isinstance(value, kind):
        return value
    raise CpgConfigError(name, value, f"a {kind.__name__}")


class AiboNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        defaults = node_defaults(NODE_NAME, DEFAULTS_FILE)
        for name, value in defaults.items():
            # dynamic typing: `-p frame_period:=1` (an int) is accepted for a double; `_as` checks types.
            self.declare_parameter(name, value, ParameterDescriptor(read_only=True, dynamic_typing=True))
        p = {name: _as(name, self.get_parameter(name).value, type(value)) for name, value in defaults.items()}
        self.throttle = float(p["log_throttle"])
        self.profile = load_robot_profile(p["profile"])
        self.sensor_map = load_sensor_map(p["profile"])
        self.encoder = UrbiEncoder(self.profile, int(p["value_decimals"]), self.sensor_map.devices)
        self.sensors = SensorReadback(self.sensor_map)
        self.link_config = LinkConfig(
            host=str(p["host"]), port=int(p["port"]), frame_period=float(p["frame_period"]),
            connect_timeout=float(p["connect_timeout"]),
            reconnect_backoff_initial=float(p["reconnect_backoff_initial"]),
            reconnect_backoff_max=float(p["reconnect_backoff_max"]), silence_timeout=float(p["silence_timeout"]),
            ping_period=float(p["ping_period"]), motors_off_on_shutdown=bool(p["motors_off_on_shutdown"]),
            realtime_priority=int(p["realtime_priority"]),
            reconnect_backoff_reset_after=float(p["reconnect_backoff_reset_after"]),
            targets_timeout=float(p["targets_timeout"]))
        self.targets: dict[str, float] = {}
        self.rejected = 0
        self._published_seq = -1
        self.diagnostics_period = float(p["diagnostics_period"])
        self.stats_window_s = max(self.diagnostics_period, 1.0)   # frame statistics span at least 1 s
        window = math.ceil(self.stats_window_s / self.link_config.frame_period) + 2
        self.link = UrbiLink(self.link_config, self.encoder, keep_write_latencies=window, sensors=self.sensors)
        self.state_pub = self.create_publisher(JointState, "joint_states", 10)
        self._create_sensor_publishers(str(p["base_frame_id"]))
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(JointState, "joint_targets", self.on_targets, 10)
        self.create_timer(self.link_config.frame_period, self.on_poll)
        self.create_timer(self.diagnostics_period, self.on_diagnostics)

    def set_parameters_atomically(self, parameter_list: list[Parameter]) -> SetParametersResult:
        """As rclpy's, but setting an undeclared parameter returns a reason naming it (rclpy's names none)."""
        try:
            return super().set_parameters_atomically(parameter_list)
        except ParameterNotDeclaredException:
            return SetParametersResult(successful=False, reason=undeclared_parameter_reason(
                parameter_list, self.list_parameters([], 0).names) + " (all read-only)")

    def start_link(self) -> None:
        """Start the link thread (connect, motors on, frames). Called by main inside the try whose finally
        closes the link, never from the constructor: a failure after the motors are on must reach close."""
        self.link.start()
        self.get_logger().info(
            f"driving {self.profile.name} at {self.link_config.host}:{self.link_config.port}, one frame every "
            f"{self.link_config.frame_period * 1000:.1f} ms")

    def on_targets(self, msg: JointState) -> None:
        try:
            if msg.velocity and len(msg.velocity) != len(msg.name):
                raise LocalProtocolError(f"{len(msg.name)} joint names but {len(msg.velocity)} velocities: "
                                         f"expected none or one per name")
            checked = self.encoder.validate_targets(msg.name, msg.position)
        except LocalProtocolError as exc:
            self.rejected += 1
            self.get_logger().warn(f"rejected joint_targets message: {exc}", throttle_duration_sec=self.throttle)
            return
        self.targets.update(checked)
        self.link.set_targets(self.targets)

    def _create_sensor_publishers(self, base_frame_id: str) -> None:
        if not base_frame_id:
            raise CpgConfigError("base_frame_id", base_frame_id, "a frame name such as base_link")
        self.base_frame_id = base_frame_id
        self.foot_names = sensor_messages.foot_names(self.profile.legs)
        self.imu_pub = self.create_publisher(Imu, "imu", 10)
        self.contacts_pub = self.create_publisher(JointState, "foot_contacts", 10)

    def _publish_sensors(self, stamp) -> None:
        """imu and foot_contacts, each once a complete new sample of valid values arrived."""
        accel = self.sensors.take_acceleration()
        if accel is not None:
            self.imu_pub.publish(sensor_messages.imu(stamp, self.base_frame_id, accel,
                                                     self.sensor_map.accel_noise_mps2))
        pressed = self.sensors.take_contacts()
        if pressed is not None:
            self.contacts_pub.publish(sensor_messages.foot_contacts(stamp, self.foot_names, pressed))

    def on_poll(self) -> None:
        """Log the link's notices, publish new read-back (joints and sensors, one stamp)."""
        self._log_notices()
        stamp = self.get_clock().now().to_msg()
        self._publish_sensors(stamp)
        seq, values = self.link.readback()
        if seq == self._published_seq or len(values) < len(self.encoder.devices):
            return
        self._published_seq = seq
        msg = JointState()
        msg.header.stamp = stamp
        msg.name = list(self.encoder.joint_names)
        msg.position = [values[n] for n in msg.name]
        self.state_pub.publish(msg)

    def _log_notices(self) -> None:
        while self.link.notices:
            kind, text = self.link.notices.popleft()
            log = self.get_logger()
            # rclpy throttles per call site: link and robot warnings each get their own
            if kind == "info":
                log.info(text)
            elif kind == "up":            # a server that accepts and drops connections must not flood the log
                log.info(text, throttle_duration_sec=self.throttle)
            elif kind == "link":
                log.warn(text, throttle_duration_sec=self.throttle)
            else:
                log.warn(text, throttle_duration_sec=self.throttle)

    def on_diagnostics(self) -> None:
        link, cfg = self.link, self.link_config
        st = DiagnosticStatus()
        st.name = "aibo_bridge: URBI link"
        st.hardware_id = f"urbi://{cfg.host}:{cfg.port}"
        if link.connected and link.targets_stale:
            st.level = DiagnosticStatus.WARN
            st.message = f"connected; no joint_targets for {cfg.targets_timeout:g} s: holding the last frame"
        elif link.connected:
            st.level, st.message = DiagnosticStatus.OK, "connected, sending joint frames"
        else:
            retry = f"; retrying in {link.retry_in_s:.2f} s" if link.retry_in_s is not None else ""
            st.level, st.message = DiagnosticStatus.ERROR, f"not connected: {link.last_error or 'connecting'}{retry}"
        values = {
            "connected": str(link.connected).lower(),
            "connections": link.connections,
            "frames_sent": link.frames_sent,
            "frames_missed": link.frames_missed,
            "values_clamped": link.values_clamped,
            "robot_errors": link.robot_errors,
            "malformed_lines": link.malformed_lines,
            "rejected_targets": self.rejected,
            "targets_stale": str(link.targets_stale).lower(),
            "frames_held": link.frames_held,
            "round_trip_ms": f"{link.rtt_s * 1000:.3f}" if link.rtt_s is not None else "",
            **{k: f"{v:.3f}" for k, v in link.frame_stats(self.stats_window_s).items()},
            "last_error": link.last_error,
        }
        values.update(self._sensor_diagnostics())
        st.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        msg = DiagnosticArray()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.status = [st]
        self.diag_pub.publish(msg)

    def _sensor_diagnostics(self) -> dict:
        return {"sensor_values_accepted": self.sensors.accepted, "sensor_values_rejected": self.sensors.rejected,
                "last_sensor_rejection": self.sensors.last_rejection}

    def destroy_node(self) -> None:
        started = self.link.started
        self.link.close()
        self._log_notices()           # what the link thread said while stopping (e.g. a last connection)
        if started:
            if self.link.motors_may_be_on and self.link_config.motors_off_on_shutdown:
                self.get_logger().error(f"URBI link closed but `motors off` could not be written to "
                                        f"{self.link_config.host}:{self.link_config.port}: the robot may still "
                                        f"be powered ({self.link.last_error})")
            else:
                self.get_logger().info("URBI link closed (streams stopped"
                                       + (", motors off)" if self.link_config.motors_off_on_shutdown else ")"))
        super().destroy_node()


SPIN_TIMEOUT_S = 0.05   # longest a stop request waits for the executor


def main(args: Optional[list[str]] = None) -> int:
    stop = STOP           # installed at import: a signal at any later point only sets the flag
    if stop.event.is_set():
        return 0
    # rclpy installs no handler of its own, so the ROS context stays valid while the link closes and its last
    # log lines go out.
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    # The link thread must get the GIL soon after its frame tick; by default a busy callback keeps it 5 ms.
    sys.setswitchinterval(0.0005)
    node: Optional[AiboNode] = None
    try:
        try:
            node = AiboNode()
        except (CpgConfigError, LocalProtocolError) as exc:
            rclpy.logging.get_logger(NODE_NAME).error(f"bad configuration: {exc}")
            return 2
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        if not stop.event.is_set():
            node.start_link()
        while not stop.event.is_set() and rclpy.ok():
            executor.spin_once(timeout_sec=SPIN_TIMEOUT_S)
    except ExternalShutdownException:
        pass
    except Exception:
        if not stop.event.is_set():
            raise
    finally:
        if node is not None:
            node.destroy_node()       # closes the link first: stop streams, motors off
        rclpy.try_shutdown()
        stop.finished()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
