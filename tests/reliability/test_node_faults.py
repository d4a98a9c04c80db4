"""cpg_node and sim_node against hostile peers and signals (real processes, real DDS): targets within the
joints' max_velocity, hostile strings quoted short, NUL in a gait rejected, undeclared parameters named,
100,000 distinct bad joint names bounded in log and memory, Ctrl-C / SIGTERM at any moment a clean exit 0."""
import signal
import struct
import time

import numpy as np
import pytest

from cpg_core import load_robot_profile
from support.cpg_streams import JointStream, ParamClient
from support.faults import assert_clean_exit, signal_group, wait_for_signal_handlers
from support.processes import NodeProcess

PROFILE = load_robot_profile("aibo_ers7")


def diagnostics(probe, prefix):
    """{key: value} of the newest /diagnostics status whose name starts with `prefix`, kept up to date."""
    from diagnostic_msgs.msg import DiagnosticArray
    latest = {}

    def on_msg(msg):
        for st in msg.status:
            if st.name.startswith(prefix) or prefix in st.name:
                latest.clear()
                latest.update({kv.key: kv.value for kv in st.values}, _message=st.message)
    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_msg, 10)
    return latest


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_cpg_node_targets_never_exceed_max_velocity_even_at_5_hz_trot_amplitude_1_5(probe):
    # unlimited, this commands 8.6x the knees' limit; the limiter keeps every step within max_velocity * dt
    diag = diagnostics(probe, "/cpg_node")
    with NodeProcess("cpg_ros", "cpg_node", ["--ros-args", "-p", "gait:=trot", "-p", "frequency_hz:=5.0",
                                             "-p", "amplitude:=1.5", "-p", "limit_joint_velocity:=true"]) as node:
        node.wait_for_line("publishing 12 joint targets", 20)
        stream = JointStream(probe, "joint_targets")
        s = stream.collect(400, 20)                       # 2 s at 200 Hz
        probe.spin_until(lambda: float(diag.get("velocity_ratio_max_total", 0)) > 0, 10, "limiter diagnostics")
        assert node.interrupt() == 0
    vmax = PROFILE.max_velocity
    assert np.all(np.abs(s.velocity) <= vmax * (1 + 1e-9)), np.max(np.abs(s.velocity) / vmax)
    dt = np.diff(s.stamp)
    assert np.all(dt > 0)
    step_ratio = np.abs(np.diff(s.position, axis=0)) / (vmax * dt[:, None])
    # continuity: no step faster than the limit (1e-3: the float seconds of a stamp resolve ~0.2 us of 5 ms)
    assert step_ratio.max() <= 1 + 1e-3, step_ratio.max()
    assert step_ratio.max() > 0.99                               # and it really was at the limit
    assert float(diag["velocity_ratio_max_total"]) > 5.0         # what the CPG asked for, reported
    assert float(diag["velocity_limited_ticks_fraction"]) > 0.5


def test_cpg_node_quotes_hostile_strings_short_rejects_nul_and_names_undeclared_parameters(probe):
    from std_msgs.msg import String
    diag = diagnostics(probe, "/cpg_node")
    with NodeProcess("cpg_ros", "cpg_node") as node:
        node.wait_for_line("publishing 12 joint targets", 20)
        pub = probe.node.create_publisher(String, "cpg/gait", 10)
        probe.spin_until(lambda: pub.get_subscription_count() > 0, 10, "cpg_node subscribed")
        pub.publish(String(data="g" * 1_000_000))
        node.wait_for_line("rejected /cpg/gait command", 10)
        # rclpy ends a str at its first NUL when it serialises; a peer that sends the bytes gets them through
        raw = b"walk\x00trot\x00"
        pub.publish(b"\x00\x01\x00\x00" + struct.pack("<I", len(raw)) + raw)
        line = node.wait_for_line("control characters", 10)
        assert "'walk\\x00trot'" in line, line
        for i in range(150):                                   # a flood of different bad gaits
            pub.publish(String(data=f"gallop{i}"))
            probe.spin_for(0.005)                              # depth 10: paced so few are dropped
        params = ParamClient(probe, "/cpg_node")
        result = params.set("no_such_parameter", 1.0)
        assert not result.successful and "'no_such_parameter'" in result.reason, result.reason
        assert "frequency_hz" in result.reason
        assert params.get("gait") == "walk"                     # nothing changed the motion
        probe.spin_until(lambda: "last_rejection_reason" in diag, 10, "diagnostics")
        # 1 MB + NUL + the flood (the undeclared parameter is refused before the node's callbacks); a node
        # stalled by the machine's load may lose a few of the flood from its depth-10 queue
        probe.spin_until(lambda: int(diag.get("rejected_total", 0)) >= 100, 10, "100 rejections")
        assert node.interrupt() == 0
    assert max(len(v) for v in diag.values()) < 400
    assert max(len(ln) for ln in node.output.splitlines()) < 600
    # throttled: a burst of 20 lines, then 5 a second (one line per rejection before)
    assert sum("rejected /cpg/gait" in ln for ln in node.output.splitlines()) <= 35


def test_sim_node_bounds_100000_distinct_unknown_joint_names_in_log_memory_and_diagnostics(probe):
    from sensor_msgs.msg import JointState
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    diag = diagnostics(probe, "sim_bridge")
    with NodeProcess("sim_bridge", "sim_node") as node:
        node.wait_for_line("sim_node ready", 30)
        pub = probe.node.create_publisher(JointState, "joint_targets",
                                          QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
        probe.spin_until(lambda: pub.get_subscription_count() > 0 and "targets_received" in diag, 10, "sim_node")
        rss_before = rss_kb(node.proc.pid)
        log_before = len(node.output)
        pad = "x" * 200
        sent = 0

        def send(messages):
            nonlocal sent
            for _ in range(messages):                            # 100 distinct names a message
                pub.publish(JointState(name=[f"bad_{sent + k:07d}_{pad}" for k in range(100)],
                                       position=[0.0] * 100))
                sent += 100
                probe.spin_for(0.002)
        send(1000)
        counted = lambda: int(diag.get("unknown_joint_name_occurrences", 0))   # noqa: E731
        deadline = time.monotonic() + 60
        last = -1
        while counted() < 100_000:
            assert time.monotonic() < deadline, (sent, counted())
            if counted() == last:                                # nothing more arriving: some were dropped
                send(20)                                         # from the depth-10 queue; more new names
            last = counted()
            probe.spin_for(1.1)                                  # a /diagnostics period
        rss_after = rss_kb(node.proc.pid)
        assert node.interrupt() == 0
    grown_log = len(node.output) - log_before
    assert grown_log < 20_000, grown_log                          # ~25 MB of names, a few throttled lines
    assert rss_after - rss_before < 10_000, (rss_before, rss_after)   # kB; the names alone are 25 MB
    assert len(diag["unknown_joint_names"]) < 2000
    assert int(diag["unknown_joint_name_occurrences"]) >= 100_000


STARTUP_DELAYS = [0.0, 0.15, 0.4, 0.8]


@pytest.mark.parametrize("delay_s", STARTUP_DELAYS)
def test_sim_node_sigterm_during_start_up_is_a_clean_exit_0(delay_s):
    with NodeProcess("sim_bridge", "sim_node") as node:
        wait_for_signal_handlers(node, 30)    # rclpy.init ran; PyBullet and the interfaces come next
        time.sleep(delay_s)                   # the moment to hit, not synchronisation
        signal_group(node, signal.SIGTERM)
        assert_clean_exit(node)
        assert "cannot start" not in node.output


@pytest.mark.parametrize("package,executable,ready", [
    ("cpg_ros", "cpg_node", "publishing 12 joint targets"), ("sim_bridge", "sim_node", "sim_node ready")],
    ids=["cpg_node", "sim_node"])
@pytest.mark.parametrize("signals,when", [
    ((signal.SIGINT,), "start-up"), ((signal.SIGTERM, signal.SIGTERM), "start-up"),
    ((signal.SIGINT, signal.SIGINT), "running"), ((signal.SIGTERM, signal.SIGINT), "running")],
    ids=["int-start", "term-term-start", "int-int-run", "term-int-run"])
def test_signals_at_any_moment_end_cpg_node_and_sim_node_with_exit_0(package, executable, ready, signals, when):
    with NodeProcess(package, executable) as node:
        wait_for_signal_handlers(node, 30)
        if when == "running":
            node.wait_for_line(ready, 30)
        else:
            time.sleep(0.05)                  # inside start-up, not synchronisation
        for sig in signals:
            signal_group(node, sig)
            time.sleep(0.01)                  # a second signal while the first stop is running
        assert_clean_exit(node)
