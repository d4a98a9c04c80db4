"""Drive sim_node + cpg_node (separate processes) with cmd_vel from a test-side rclpy node and record the result.

Shared by tests/cpg_ros/test_cmd_vel_sim.py and benchmarks/bench_steering.py:

    with CmdVelRig(cpg_args=["-p", "gait:=walk"]) as rig:
        rig.drive(0.2, 0.0, seconds=5.0)          # Twist at 10 Hz, like a teleop
        path = rig.odom_since(t0)                 # (t, x, y, yaw) rows from /odom
        rig.silence(1.5)                          # stop publishing: cmd_vel_timeout_s stops the robot

By default the graph runs on simulated time (sim_node `sim_time:=true` at real-time factor 0.5, cpg_node
`use_sim_time:=true`): every duration here (drive, silence) and every stamp is simulated seconds, and each node
has twice the wall time per simulated second, so a loaded machine (cpg_node missing its 200 Hz ticks) changes
what is measured less. /diagnostics' achieved rate is recorded with the results.
"""
from __future__ import annotations

import math
import time
from typing import Iterable

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from graph_processes import NodeProcess

TELEOP_PERIOD_S = 0.1   # 10 Hz, teleop_twist_keyboard's key-repeat rate


def yaw_of(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def stamp_s(msg) -> float:
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


class CmdVelRig:
    def __init__(self, cpg_args: Iterable[str] = (), sim_args: Iterable[str] = (), name: str = "cmd_vel_rig",
                 sim_time: bool = True, real_time_factor: float = 0.5) -> None:
        self.cpg_args, self.sim_args, self.name = list(cpg_args), list(sim_args), name
        if sim_time:
            self.sim_args += ["-p", "sim_time:=true", "-p", f"real_time_factor:={real_time_factor}"]
            self.cpg_args += ["-p", "use_sim_time:=true"]
        self.odom: list[tuple[float, float, float, float]] = []
        self.amplitude: list[tuple[float, float]] = []      # (t, mean J1 oscillator amplitude r) from cpg/state
        self.diagnostics: list[dict[str, str]] = []
        self.commands: list[tuple[float, float, float]] = []  # (wall time, linear.x, angular.z) published

    # ------------------------------------------------------------------------------------------ lifetime
    def __enter__(self) -> "CmdVelRig":
        if not rclpy.ok():
            rclpy.init()
        self.sim = NodeProcess("sim_bridge", "sim_node", ["--ros-args", *self.sim_args]).__enter__()
        self.cpg = NodeProcess("cpg_ros", "cpg_node", ["--ros-args", *self.cpg_args]).__enter__()
        self.node = rclpy.create_node(f"{self.name}_{id(self) % 100000}")
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        self.pub = self.node.create_publisher(Twist, "cmd_vel", reliable)
        self.node.create_subscription(Odometry, "odom", self._on_odom, 50)
        self.node.create_subscription(JointState, "cpg/state", self._on_state, 50)
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, 10)
        self.reset_client = self.node.create_client(Trigger, "reset")
        self.sim.wait_for_line("sim_node ready", timeout=60)
        self.cpg.wait_for_line("publishing", timeout=60)
        self.spin_until(lambda: self.odom and self.amplitude and self.pub.get_subscription_count() > 0, 30,
                        "odom, cpg/state and a cmd_vel subscriber")
        return self

    def __exit__(self, *exc) -> None:
        self.executor.remove_node(self.node)
        self.node.destroy_node()
        for proc in (self.cpg, self.sim):
            proc.__exit__(None, None, None)

    def alive(self) -> bool:
        return self.sim.alive() and self.cpg.alive()

    # ------------------------------------------------------------------------------------------ callbacks
    def _on_odom(self, m: Odometry) -> None:
        p = m.pose.pose
        self.odom.append((stamp_s(m), p.position.x, p.position.y, yaw_of(p.orientation)))

    def _on_state(self, m: JointState) -> None:
        j1 = [r for n, r in zip(m.name, m.effort) if "j1" in n]
        self.amplitude.append((stamp_s(m), float(np.mean(j1)) if j1 else float("nan")))

    def _on_diag(self, m: DiagnosticArray) -> None:
        for st in m.status:
            if st.name.endswith(": CPG"):
                values = {kv.key: kv.value for kv in st.values}
                values["message"] = st.message
                self.diagnostics.append(values)

    # ------------------------------------------------------------------------------------------ actions
    def spin_until(self, condition, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            if time.monotonic() > deadline:
                raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
            self.executor.spin_once(timeout_sec=0.02)

    def spin_for(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.02, max(0.0, end - time.monotonic())))

    def publish(self, linear_x: float, angular_z: float, linear_y: float = 0.0) -> None:
        msg = Twist()
        msg.linear.x, msg.linear.y, msg.angular.z = float(linear_x), float(linear_y), float(angular_z)
        self.pub.publish(msg)
        self.commands.append((time.time(), float(linear_x), float(angular_z)))

    def drive(self, linear_x: float, angular_z: float, seconds: float, period_s: float = TELEOP_PERIOD_S) -> None:
        """Publish the Twist every period_s for `seconds` of the graph's time, spinning in between."""
        start = self.now()
        next_pub = start
        deadline = time.monotonic() + 10.0 * seconds + 30.0
        while self.now() < start + seconds:
            if self.now() >= next_pub:
                self.publish(linear_x, angular_z)
                next_pub += period_s
            self.executor.spin_once(timeout_sec=0.01)
            if time.monotonic() > deadline:
                raise TimeoutError(f"the graph's clock did not advance {seconds} s")

    def silence(self, seconds: float) -> None:
        """Publish nothing (a lost teleop) for `seconds` of the graph's time, recording."""
        start = self.now()
        self.spin_until(lambda: self.now() >= start + seconds, 10.0 * seconds + 30.0, f"{seconds} s of graph time")

    def reset(self) -> None:
        """Stop the drive (all-zero Twist), wait for the stance, put the robot back at the start."""
        self.publish(0.0, 0.0)
        self.spin_until(lambda: abs(self.amplitude[-1][1]) < 0.05, 10, "the stance after a zero Twist")
        future = self.reset_client.call_async(Trigger.Request())
        self.spin_until(future.done, 10, "sim_node reset")
        # odom published before the reset may still be arriving: a caller taking odom[-1] as its start must get a
        # pose from after the reset (the square's start was once the previous run's end, 1.6 m away)
        after = self.now() + 0.1
        self.spin_until(lambda: self.now() > after, 10, "odom after the reset")

    # ------------------------------------------------------------------------------------------ data
    def now(self) -> float:
        return self.odom[-1][0]

    def odom_since(self, t0: float, t1: float = math.inf) -> np.ndarray:
        rows = [r for r in self.odom if t0 <= r[0] <= t1]
        return np.array(rows) if rows else np.zeros((0, 4))

    def achieved_rate_hz(self) -> float:
        """cpg_node's achieved joint_targets rate (node clock) over the last diagnostics reports."""
        rates = [float(d["rate_hz_achieved"]) for d in self.diagnostics[-5:] if d.get("rate_hz_achieved")]
        return float(np.median(rates)) if rates else math.nan


CYCLE_AVERAGE_S = 0.5   # one gait cycle at 2 Hz: the trunk yaws +-5 deg within every stride


def heading_change(t: np.ndarray, yaw_unwrapped: np.ndarray, average_s: float = CYCLE_AVERAGE_S) -> float:
    """Mean heading over the window's last cycle minus over its first: drift, not the stride's own yaw swing."""
    first = yaw_unwrapped[t <= t[0] + average_s]
    last = yaw_unwrapped[t >= t[-1] - average_s]
    return float(np.mean(last) - np.mean(first))


def planar(path: np.ndarray) -> dict[str, float]:
    """Forward speed along the start heading, lateral drift, heading change (cycle means) and mean yaw rate of an
    odom window."""
    t, x, y, yaw = path.T
    yaw_u = np.unwrap(yaw)
    dt = t[-1] - t[0]
    turned = heading_change(t, yaw_u)
    c, s = math.cos(yaw_u[0]), math.sin(yaw_u[0])
    dx, dy = x[-1] - x[0], y[-1] - y[0]
    along = np.sum(np.diff(x) * np.cos(yaw_u[:-1]) + np.diff(y) * np.sin(yaw_u[:-1]))
    return {"duration_s": float(dt), "speed_mps": float(along / dt), "forward_m": float(c * dx + s * dy),
            "lateral_m": float(-s * dx + c * dy), "heading_change_rad": turned,
            # the heading change compares cycle means: a window of one cycle or less has no rate
            "yaw_rate_rad_s": turned / (dt - CYCLE_AVERAGE_S) if dt > CYCLE_AVERAGE_S else math.nan}
