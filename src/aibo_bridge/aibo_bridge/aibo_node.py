"""aibo_node: joint targets from ROS -> URBI 1 frames to an AIBO ERS-7; the robot's read-back -> joint_states.

Topics: subscribes `joint_targets` (sensor_msgs/JointState, radians, any subset of the profile's joints);
publishes `joint_states` (sensor_msgs/JointState, radians, from the robot's streamed read-back), `imu`
(sensor_msgs/Imu: the accelerometer) and `foot_contacts` (sensor_msgs/JointState: the paw switches), laid out as
sim_node's (see sensor_messages), and `/diagnostics` (diagnostic_msgs/DiagnosticArray: link state, frames,
errors, round-trip time, rejected sensor values).
Parameters and their defaults: config/aibo_node.yaml. The socket lives in `transport.UrbiLink`'s thread.
Stops cleanly on SIGINT/SIGTERM at any moment (cpg_node_kit.stop: a flag, never an exception), so the link's
close (stop the streams, `motors off`) always runs.
"""
from __future__ import annotations

from cpg_node_kit.stop import STOP

STOP.install()   # before the slow imports: a Ctrl-C from here on is a clean stop (cpg_node_kit.stop)

import math  # noqa: E402
import sys  # noqa: E402
from typing import Optional  # noqa: E402

import numpy as np  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.clock import Clock, ClockType  # noqa: E402
from rclpy.node import Node  # noqa: E402
from sensor_msgs.msg import Imu, JointState  # noqa: E402

from cpg_core.errors import CpgConfigError  # noqa: E402
from cpg_core.profile import load_robot_profile  # noqa: E402
from cpg_node_kit.diagnostics import ERROR, OK, WARN, diagnostic_array, diagnostic_status  # noqa: E402
from cpg_node_kit.joint_targets import JointTargetContract  # noqa: E402
from cpg_node_kit.joint_targets import receive as receive_targets  # noqa: E402
from cpg_node_kit.main import run_node  # noqa: E402
from cpg_node_kit.parameters import declare_parameters  # noqa: E402
from cpg_node_kit.rejections import RejectionLog  # noqa: E402

from . import sensor_messages  # noqa: E402
from .sensor_readback import SensorReadback  # noqa: E402
from .transport import LinkConfig, UrbiLink  # noqa: E402
from .urbi import LocalProtocolError, UrbiEncoder  # noqa: E402
from .urbi.sensors import load_sensor_map  # noqa: E402

NODE_NAME = "aibo_node"
PARAMS_FILE = "aibo_node.yaml"


class AiboNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p = declare_parameters(self, PARAMS_FILE)
        self.throttle = p["reject_log_period_s"]
        self.rejections = RejectionLog(self.get_logger(), self.throttle)
        # unknown names and clamps: logged the same way, not counted as rejections
        self.warnings = RejectionLog(self.get_logger(), self.throttle, prefix="")
        self.profile = load_robot_profile(p["profile"])
        self.contract = JointTargetContract.for_profile(self.profile)
        self.sensor_map = load_sensor_map(p["profile"])
        try:
            self.encoder = UrbiEncoder(self.profile, p["value_decimals"], self.sensor_map.devices)
        except LocalProtocolError as exc:   # a profile whose URBI devices cannot be written safely
            raise CpgConfigError("profile", p["profile"], f"a profile with valid URBI devices ({exc})") from None
        self.sensors = SensorReadback(self.sensor_map)
        self.link_config = LinkConfig(
            host=p["host"], port=p["port"], frame_period_s=p["frame_period_s"],
            connect_timeout_s=p["connect_timeout_s"], reconnect_backoff_initial_s=p["reconnect_backoff_initial_s"],
            reconnect_backoff_max_s=p["reconnect_backoff_max_s"], silence_timeout_s=p["silence_timeout_s"],
            ping_period_s=p["ping_period_s"], motors_off_on_shutdown=p["motors_off_on_shutdown"],
            realtime_priority=p["realtime_priority"],
            reconnect_backoff_reset_after_s=p["reconnect_backoff_reset_after_s"],
            targets_timeout_s=p["targets_timeout_s"])
        self.targets: dict[str, float] = {}
        # the contract merges into a full vector; this bridge sends only the joints named so far (self.targets)
        self._no_targets = np.zeros(len(self.contract.joint_names))
        self._published_seq = -1
        self.diagnostics_period_s = p["diagnostics_period_s"]
        self.stats_window_s = max(self.diagnostics_period_s, 1.0)   # frame statistics span at least 1 s
        window = math.ceil(self.stats_window_s / self.link_config.frame_period_s) + 2
        self.link = UrbiLink(self.link_config, self.encoder, keep_write_latencies=window, sensors=self.sensors)
        self.state_pub = self.create_publisher(JointState, "joint_states", 10)
        self._create_sensor_publishers(str(p["base_frame_id"]))
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(JointState, "joint_targets", self.on_targets, 10)
        # steady timers: the robot's pace is the wall clock's, also when other nodes run on simulated time
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(self.link_config.frame_period_s, self.on_poll, clock=steady)
        self.create_timer(self.diagnostics_period_s, self.on_diagnostics, clock=steady)

    def start_link(self) -> None:
        """Start the link thread (connect, motors on, frames). Called by run_node inside the try whose finally
        closes the link, never from the constructor: a failure after the motors are on must reach close."""
        # The link thread must get the GIL soon after its frame tick; by default a busy callback keeps it 5 ms.
        sys.setswitchinterval(0.0005)
        self.link.start()
        self.get_logger().info(
            f"driving {self.profile.name} at {self.link_config.host}:{self.link_config.port}, one frame every "
            f"{self.link_config.frame_period_s * 1000:.1f} ms")

    def on_targets(self, msg: JointState) -> None:
        update = receive_targets(self.contract, self._no_targets, msg, self.rejections, self.warnings)
        if update is None or not update.named:
            return
        self.targets.update(update.named)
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
        if link.connected and link.targets_stale:
            level = WARN
            message = f"connected; no joint_targets for {cfg.targets_timeout_s:g} s: holding the last frame"
        elif link.connected:
            level, message = OK, "connected, sending joint frames"
        else:
            retry = f"; retrying in {link.retry_in_s:.2f} s" if link.retry_in_s is not None else ""
            level, message = ERROR, f"not connected: {link.last_error or 'connecting'}{retry}"
        values = {
            "connected": link.connected,
            "connections": link.connections,
            "frames_sent": link.frames_sent,
            "frames_missed": link.frames_missed,
            "values_clamped": link.values_clamped,
            "robot_errors": link.robot_errors,
            "malformed_lines": link.malformed_lines,
            **self.rejections.diagnostic_values(),
            **self.contract.diagnostic_values(),
            "targets_stale": link.targets_stale,
            "frames_held": link.frames_held,
            "round_trip_ms": link.rtt_s * 1000 if link.rtt_s is not None else None,
            **link.frame_stats(self.stats_window_s),
            "last_error": link.last_error,
        }
        values.update(self._sensor_diagnostics())
        status = diagnostic_status("aibo_bridge: URBI link", f"urbi://{cfg.host}:{cfg.port}", level, message, values)
        self.diag_pub.publish(diagnostic_array(self.get_clock().now().to_msg(), status))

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


def main(args: Optional[list[str]] = None) -> int:
    return run_node(NODE_NAME, AiboNode, args=args, start=AiboNode.start_link)


if __name__ == "__main__":
    raise SystemExit(main())
