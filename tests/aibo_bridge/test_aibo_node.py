"""aibo_node as a real process against the mock URBI server over loopback TCP, with a real DDS probe."""
import math
import re
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile

from aibo_bridge.mock_server import ServerThread
from support.processes import NodeProcess

pytestmark = pytest.mark.realtime   # wall-clock rates and schedules: run alone (Makefile)

PROFILE = load_robot_profile("aibo_ers7")
NAMES = list(PROFILE.joint_names)
DEVICES = [j.urbi.device for j in PROFILE.joints]
HARDWARE_MAPPING = PROFILE.hardware_mapping   # what the launch files give cpg_node in front of a robot
CFG = load_yaml("mock_urbi_server.yaml")
STANCE = [0.1, 0.3, 0.9] * 4           # rad, J1 J2 J3 of every leg, inside every device range


def node_args(port, **params):
    args = ["--ros-args", "-p", f"port:={port}"]
    for k, v in params.items():
        args += ["-p", f"{k}:={v}"]
    return args


class Topics:
    """Subscriptions on the probe: latest joint_states and diagnostics values."""

    def __init__(self, probe):
        self.probe = probe
        self.states: list = []
        self.diag: dict = {}
        self.diag_level = None
        self.diag_history: list = []
        self.targets_pub = probe.node.create_publisher(JointState, "joint_targets", 10)
        probe.node.create_subscription(JointState, "joint_states", self._on_state, 10)
        probe.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, 10)

    def _on_state(self, msg):
        self.states.append((time.monotonic(), list(msg.name), list(msg.position)))

    def _on_diag(self, msg):
        for st in msg.status:
            if st.name == "aibo_bridge: URBI link":
                self.diag = {kv.key: kv.value for kv in st.values}
                self.diag_level = st.level
                self.diag_history.append((time.monotonic(), self.diag))

    def publish(self, positions, names=NAMES, velocity=()):
        msg = JointState()
        msg.name = list(names)
        msg.position = [float(p) for p in positions]
        msg.velocity = list(velocity)
        self.targets_pub.publish(msg)

    def publish_until(self, positions, condition, timeout, what):
        """Publish targets every ~20 ms (like a CPG) while waiting for `condition`."""
        self.probe.publish_until(lambda: self.publish(positions), condition, timeout, what)


def world_degrees(srv):
    return srv.call(lambda s: [s.world.devices[d].position for d in DEVICES])


def near(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def test_bridge_drives_the_mock_joints_and_publishes_joint_states(server, probe):
    topics = Topics(probe)
    with NodeProcess("aibo_bridge", "aibo_node", node_args(server.port)) as node:
        node.wait_for_line("connected to 127.0.0.1", 15)
        target_deg = [math.degrees(p) for p in STANCE]
        topics.publish_until(STANCE, lambda: near(world_degrees(server), target_deg, 0.01), 10,
                             "the mock's joints at the targets")
        assert server.call(lambda s: [s.world.devices[d].load for d in DEVICES]) == [1.0] * 12   # motors on
        probe.spin_until(lambda: topics.states and near(topics.states[-1][2], STANCE, 1e-4), 5,
                         "joint_states at the targets (radians)")
        assert topics.states[-1][1] == NAMES
        # a moving target: the read-back follows within the servo lag (<= 3 frames + one stream cycle)
        t0, errors = time.monotonic(), []
        while time.monotonic() - t0 < 2.0:
            t = time.monotonic() - t0
            moving = [p + 0.2 * math.sin(2 * math.pi * 0.5 * t) for p in STANCE]
            topics.publish(moving)
            probe.spin_for(0.02)
            if t > 0.5 and topics.states:
                errors.append(abs(topics.states[-1][2][0] - moving[0]))
        # it follows: a read-back that stood still would be off by up to the whole 0.2 rad swing (how closely it
        # follows in time, the servo and frame lag, is bench_aibo's job, not a wall-clock bar a busy CI can break)
        assert float(np.median(errors)) < 0.5 * 0.2, errors
        probe.spin_until(lambda: topics.diag.get("round_trip_ms"), 5, "round-trip time on /diagnostics")
        assert topics.diag["connected"] == "true" and int(topics.diag["frames_sent"]) > 30
        assert float(topics.diag["round_trip_ms"]) > 0.0     # measured (how fast: bench_aibo)
        assert float(topics.diag["frame_rate_hz"]) > 5.0 and float(topics.diag["write_latency_p99_ms"]) >= 0.0
        assert topics.diag["robot_errors"] == "0" and topics.diag["malformed_lines"] == "0"
        assert node.interrupt() == 0
    # clean shutdown: streams stopped and motors off on the robot
    assert server.call(lambda s: [s.world.devices[d].load for d in DEVICES]) == [0.0] * 12
    assert server.call(lambda s: sum(len(c.session.loops) for c in s.clients)) == 0
    assert "Traceback" not in node.output


def test_hostile_targets_are_rejected_with_a_log_and_never_reach_the_robot(server, probe):
    topics = Topics(probe)
    with NodeProcess("aibo_bridge", "aibo_node", node_args(server.port)) as node:
        node.wait_for_line("connected to 127.0.0.1", 15)
        target_deg = [math.degrees(p) for p in STANCE]
        topics.publish_until(STANCE, lambda: near(world_degrees(server), target_deg, 0.01), 10, "stance")
        statements_before = server.call(lambda s: s.world.statements)
        # names the profile does not have are ignored and warned about (the bridges' one contract)
        topics.publish([0.0], names=["legLF1.val = 0; motors off"])
        line = node.wait_for_line("unknown joint", 10)
        assert "legLF1.val = 0; motors off" in line and "ignored" in line
        topics.publish([0.0], names=["lf_j1_rotator\nmotors off;"])
        topics.publish([math.nan] + STANCE[1:])
        topics.publish([math.inf] + STANCE[1:])
        topics.publish(STANCE[:3])                                   # 12 names, 3 positions
        topics.publish(STANCE, velocity=[0.0])                       # 12 names, 1 velocity
        probe.spin_until(lambda: topics.diag.get("rejected_total") == "4", 10, "4 rejected messages")
        probe.spin_until(lambda: topics.diag.get("unknown_joint_name_occurrences") == "2", 10, "2 unknown names")
        assert node.alive()
        assert near(world_degrees(server), target_deg, 0.01)           # motion unchanged
        assert server.call(lambda s: [s.world.devices[d].load for d in DEVICES]) == [1.0] * 12
        assert server.call(lambda s: s.world.statements) > statements_before   # frames kept flowing
        assert topics.diag["robot_errors"] == "0"
        # a target beyond the joint's limits is clamped to it, warned about with the value and range, counted
        topics.publish([1e308] + STANCE[1:])
        line = node.wait_for_line("is outside its limits", 10)
        assert "lf_j1_rotator" in line and "1e+308" in line and "clamped to" in line
        probe.spin_until(lambda: topics.diag.get("clamped_joints_total") == "1", 10, "the clamp counted")
        assert node.interrupt() == 0


def test_garbage_and_errors_from_the_robot_are_counted_not_fatal(server, probe):
    topics = Topics(probe)
    with NodeProcess("aibo_bridge", "aibo_node", node_args(server.port)) as node:
        node.wait_for_line("connected to 127.0.0.1", 15)
        server.call(lambda s: s.send_garbage())
        server.call(lambda s: s.send_garbage(b"[00000001:notag] !!! Unknown identifier: U1.foo"))
        server.call(lambda s: s.send_garbage(b"x" * 20000))
        node.wait_for_line("malformed line from the robot", 10)
        probe.spin_until(lambda: topics.diag.get("malformed_lines") == "2"
                         and topics.diag.get("robot_errors") == "1", 10, "2 malformed lines and 1 robot error")
        n = len(topics.states)
        topics.publish_until(STANCE, lambda: len(topics.states) > n + 10, 5, "joint_states still flowing")
        assert topics.diag["connected"] == "true" and node.alive()
        assert node.interrupt() == 0


def test_silent_robot_is_detected_and_the_bridge_reconnects(server, probe):
    topics = Topics(probe)
    with NodeProcess("aibo_bridge", "aibo_node", node_args(server.port, silence_timeout_s=0.5,
                                                             reconnect_backoff_initial_s=0.1)) as node:
        node.wait_for_line("connected to 127.0.0.1", 15)
        server.call(lambda s: setattr(s.faults, "silent", True))
        node.wait_for_line("robot silent for", 10)
        server.call(lambda s: setattr(s.faults, "silent", False))
        probe.spin_until(lambda: topics.diag.get("connections") == "2" and topics.diag.get("connected") == "true",
                         15, "a second connection")
        assert node.interrupt() == 0


def test_reconnects_after_the_server_is_killed_and_restarted_on_the_same_port(probe):
    topics = Topics(probe)
    mock = NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0"])
    try:
        port = int(re.search(r"listening on 127\.0\.0\.1:(\d+)",
                             mock.wait_for_line("mock_urbi_server listening on", 10)).group(1))
        with NodeProcess("aibo_bridge", "aibo_node",
                         node_args(port, reconnect_backoff_initial_s=0.1, reconnect_backoff_max_s=0.4)) as node:
            node.wait_for_line("connected to 127.0.0.1", 15)
            topics.publish_until(STANCE, lambda: topics.states and near(topics.states[-1][2], STANCE, 1e-3), 10,
                                 "joint_states at the first targets")
            mock.kill()                                            # the robot dies (SIGKILL)
            node.wait_for_line("lost", 10)
            node.wait_for_line("Connection refused", 10)           # backing off, not crashing
            moved = [p + 0.2 for p in STANCE]
            for _ in range(5):                                     # targets during the outage: only the latest
                topics.publish([p + 0.5 for p in STANCE])          # counts, nothing is queued for replay
                probe.spin_for(0.02)
            topics.publish(moved)
            probe.spin_for(0.2)
            mock = NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", str(port)])
            mock.wait_for_line("listening on", 10)
            probe.spin_until(lambda: len(re.findall("connected to 127.0.0.1", node.output)) == 2, 15,
                             "the second connection")
            # the CPG keeps publishing (targets older than targets_timeout_s are held, not sent)
            topics.publish_until(moved, lambda: topics.states and near(topics.states[-1][2], moved, 1e-3), 10,
                                 "joint_states at the latest target")
            assert node.alive() and "Traceback" not in node.output
            assert node.interrupt() == 0
    finally:
        mock.kill()


def test_bad_parameters_exit_with_a_clear_message():
    with NodeProcess("aibo_bridge", "aibo_node", node_args(54000, reconnect_backoff_max_s=0.01)) as node:
        node.proc.wait(20)
        assert node.proc.returncode == 2
        assert "reconnect_backoff_max_s = 0.01 is not allowed" in node.output


def test_whole_ros_path_cpg_node_to_aibo_node_to_mock_robot_and_back(server, probe):
    """cpg_node -> joint_targets -> aibo_node -> URBI/TCP -> mock robot -> read-back -> joint_states.

    cpg_node runs the robot's hardware mapping, as aibo.launch.py and bringup.launch.py bridge:=aibo start it
    (the simulator's foot-path default asks the servos for a fast swing the real ERS-7 was never tuned on)."""
    topics = Topics(probe)
    targets = []
    probe.node.create_subscription(JointState, "joint_targets",
                                   lambda m: targets.append((time.monotonic(), list(m.position))), 10)
    with NodeProcess("aibo_bridge", "aibo_node", node_args(server.port)) as bridge, \
            NodeProcess("cpg_ros", "cpg_node", ["--ros-args", "-p", f"mapping:={HARDWARE_MAPPING}"]) as cpg:
        bridge.wait_for_line("connected to 127.0.0.1", 15)
        probe.spin_until(lambda: len(targets) > 10 and len(topics.states) > 10, 20,
                         "joint_targets from cpg_node and joint_states from aibo_node")
        start, t0 = len(topics.states), time.monotonic()
        probe.spin_for(2.0)                                      # measurement window: 4 gait cycles at 2 Hz
        probe.spin_until(lambda: sum(1 for t, _ in topics.diag_history if t >= t0) >= 2, 5, "2 diagnostics")
        window = topics.states[start:]
        # resampling: cpg_node publishes at 200 Hz, the robot gets at most one frame per 32 ms period
        (ta, da), (tb, db) = [h for h in topics.diag_history if h[0] >= t0][:1] + topics.diag_history[-1:]
        frame_rate = (int(db["frames_sent"]) - int(da["frames_sent"])) / (tb - ta)
        target_rate = sum(1 for t in targets if t[0] >= t0) / (time.monotonic() - t0)
        assert 0 < frame_rate <= 40.0 and target_rate > 1.5 * 40.0, (frame_rate, target_rate)
        lf_j1 = [math.degrees(s[2][0]) for s in window]
        commanded = [math.degrees(t[1][0]) for t in targets if t[0] >= window[0][0]]
        assert len(window) > 40                                   # streamed at ~31 Hz
        assert max(commanded) - min(commanded) > 30.0             # the CPG swings J1 (paper: +-28 deg)
        # the robot's J1 swings too, around the same centre (amplitude reduced by the 4.87 rad/s speed limit)
        assert max(lf_j1) - min(lf_j1) > 0.5 * (max(commanded) - min(commanded))
        centre = lambda xs: (max(xs) + min(xs)) / 2
        assert abs(centre(lf_j1) - centre(commanded)) < 5.0
        robot = world_degrees(server)
        assert any(abs(v) > 1.0 for v in robot)                    # the mock's joints really moved
        assert cpg.interrupt() == 0 and bridge.interrupt() == 0
