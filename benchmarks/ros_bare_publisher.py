"""Baseline for bench_ros: a bare rclpy timer publishing the same 12-joint JointState as cpg_node, nothing else.

Same QoS (reliable, depth 10), same names, positions and velocities filled with cheap values, header stamp from
the node clock, the same tick loop (cpg_node_kit.tick_thread, as cpg_node on wall-clock time) and the same main
as every node (cpg_node_kit.run_node: Ctrl-C sets a flag and exits 0): the difference to cpg_node is exactly the
CPG's work.
Usage: python benchmarks/ros_bare_publisher.py --rate 500 [--topic bare/joint_targets] [--realtime-priority P]
[--cpu N] (--realtime-priority: SCHED_FIFO for its threads, as cpg_node's realtime_priority parameter does;
--cpu: its tick's thread on CPU N, as cpg_node's cpu_affinity).
(benchmarks start it with `start`, in its own process group, and end it with `stop`).
"""
from __future__ import annotations

import argparse
import math
import os
import signal
import subprocess
import sys
from pathlib import Path

from cpg_node_kit.stop import STOP

STOP.install()   # before rclpy, as every node does: a Ctrl-C from here on is a clean stop

from node_parameters import node_defaults  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.utilities import remove_ros_args  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from cpg_core import load_robot_profile  # noqa: E402
from cpg_node_kit.main import run_node  # noqa: E402
from cpg_node_kit.realtime import set_fifo_priority  # noqa: E402
from cpg_node_kit.tick_thread import TickThread  # noqa: E402


def start(rate_hz: float, topic: str = "bare/joint_targets", realtime_priority: int = 0,
          cpu: int = -1) -> subprocess.Popen:
    """This publisher as a process of its own (environment as for the nodes: DDS stays on this machine)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "scripts"))
    from graph_processes import ros_env
    return subprocess.Popen([sys.executable, __file__, "--rate", str(rate_hz), "--topic", topic,
                             "--realtime-priority", str(realtime_priority), "--cpu", str(cpu)], env=ros_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)


def stop(proc: subprocess.Popen) -> None:
    """Ctrl-C to its process group; killed if it has not ended within 10 s."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(5)


class BarePublisher(Node):
    """The JointState publisher alone, its tick paced as cpg_node paces its own on wall-clock time
    (cpg_node_kit.tick_thread): the two differ only by the CPG's work."""

    def __init__(self, topic: str, rate_hz: float, realtime_priority: int, cpu: int = -1) -> None:
        super().__init__("ros_bare_publisher")
        self._pub = self.create_publisher(JointState, topic,
                                          QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        self._msg = JointState(name=list(load_robot_profile(node_defaults("cpg_node")["profile"]).joint_names))
        self.tick_thread = TickThread(1.0 / rate_hz, self._tick, cpu=cpu)   # run by run_node, as cpg_node's
        scheduling = set_fifo_priority(realtime_priority)
        self.tick_thread.realtime_priority = realtime_priority   # as cpg_node: the loop above the rest
        self.get_logger().info(f"publishing on {self._pub.topic_name} at {rate_hz:g} Hz, scheduling {scheduling}")

    def _tick(self) -> None:
        now = self.get_clock().now()
        x = math.sin(now.nanoseconds * 1e-9)
        msg = self._msg
        msg.header.stamp = now.to_msg()
        msg.position = [x] * len(msg.name)
        msg.velocity = [x] * len(msg.name)
        self._pub.publish(msg)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv if argv is None else argv
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rate", type=float, default=float(node_defaults("cpg_node")["rate_hz"]),
                        help="publish rate, Hz (default: cpg_node's rate_hz)")
    parser.add_argument("--topic", default="bare/joint_targets")
    parser.add_argument("--realtime-priority", type=int, default=0, help="SCHED_FIFO priority 1-99 (0: off)")
    parser.add_argument("--cpu", type=int, default=-1, help="the tick's thread on this CPU (-1: any)")
    args = parser.parse_args(remove_ros_args(argv)[1:])

    def make() -> BarePublisher:
        return BarePublisher(args.topic, args.rate, args.realtime_priority, args.cpu)

    return run_node("ros_bare_publisher", make, args=argv)


if __name__ == "__main__":
    sys.exit(main())
