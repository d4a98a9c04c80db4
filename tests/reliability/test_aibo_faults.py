"""aibo_node against hostile URBI peers (real process, real TCP, every byte recorded): a server that accepts and
closes in a loop, one that never reads, one that sends garbage, one that dies and comes back; oversized and
flooded joint_targets. Whatever happens, a run that wrote `motors on;` ends with `motors off;` on the wire and
the log stays bounded."""
import re
import signal
import time

import pytest

from cpg_node_kit.joint_targets import UNKNOWN_NAMES_KEPT
from support.faults import assert_clean_stop, signal_group, start_aibo_node
from support.recording_urbi import RecordingUrbiServer

pytestmark = pytest.mark.realtime   # wall-clock rates and schedules: run alone (Makefile)


def wait_for(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, f"timed out after {timeout} s waiting for {what}"
        time.sleep(0.01)


def test_banner_then_close_reconnects_on_the_exponential_schedule_up_to_the_cap_and_logs_throttled():
    # before the fix the back-off reset on every ident line: a connection every 0.25 s, each one logged
    with RecordingUrbiServer("banner_then_close") as server, \
            start_aibo_node(server.port, reconnect_backoff_initial_s=0.25, reconnect_backoff_max_s=1.0) as node:
        wait_for(lambda: server.connection_count() >= 6, 20, "6 connections")
        opened = [c.opened_at for c in server.connections[:6]]
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)
    gaps = [b - a for a, b in zip(opened, opened[1:])]
    expected = [0.25, 0.5, 1.0, 1.0, 1.0]            # doubling, then the cap
    for gap, want in zip(gaps, expected):
        assert want * 0.9 <= gap <= want + 0.6, (gaps, expected)   # + connect, banner and scheduling time
    # 6 connections and their failures in ~4 s: the log is throttled to a line per kind per reject_log_period_s (2 s)
    assert len(re.findall("connected to 127.0.0.1", node.output)) <= 3, node.output[-3000:]
    assert len(re.findall("retrying in", node.output)) <= 3, node.output[-3000:]


def test_a_robot_that_never_reads_gets_a_blocked_write_reason_and_motors_off_on_a_last_connection(probe):
    # frames at 2 kHz fill the socket buffers (~2 MB on loopback) within a few seconds
    from sensor_msgs.msg import JointState
    from cpg_core import load_robot_profile
    profile = load_robot_profile("aibo_ers7")
    pub = probe.node.create_publisher(JointState, "joint_targets", 10)
    with RecordingUrbiServer("never_read") as server, \
            start_aibo_node(server.port, frame_period_s=0.0005, targets_timeout_s=1000.0,
                            reconnect_backoff_initial_s=5.0, reconnect_backoff_max_s=5.0) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        probe.spin_until(lambda: pub.get_subscription_count() > 0, 10, "aibo_node subscribed")
        pub.publish(JointState(name=list(profile.joint_names),
                               position=((profile.lower + profile.upper) / 2).tolist()))
        line = node.wait_for_line("write was blocked", 40)
        assert "not reading" in line and "timed out" not in line, line
        signal_group(node, signal.SIGINT)
        code = node.proc.wait(20)
        server.drain()
        node.kill()
    assert code == 0 and "Traceback" not in node.output, node.output[-3000:]
    assert not server.motors_left_on(), (server.wire()[-300:], node.output[-2000:])
    assert b"motors off;" in server.wire()


def test_garbage_from_the_robot_is_counted_logged_throttled_and_the_stop_is_clean():
    with RecordingUrbiServer("garbage") as server, start_aibo_node(server.port, reject_log_period_s=2.0) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        node.wait_for_line("malformed line from the robot", 10)
        time.sleep(2.5)   # a measurement window: ~50 garbage lines arrive in it
        signal_group(node, signal.SIGTERM)
        assert_clean_stop(node, server)
    lines = node.output.splitlines()
    robot_lines = [ln for ln in lines if "malformed line" in ln or "robot error" in ln]
    assert 1 <= len(robot_lines) <= 4, robot_lines                    # throttled, not one per line
    assert max(len(ln) for ln in lines) < 1000                          # the 20 kB line is quoted short
    assert b"motors off;" in server.wire()


def test_a_robot_killed_and_restarted_on_the_same_port_gets_motors_off_from_the_new_connection():
    first = RecordingUrbiServer("readback").__enter__()
    port = first.port
    node = start_aibo_node(port, reconnect_backoff_initial_s=0.2, reconnect_backoff_max_s=0.4, silence_timeout_s=0.5)
    try:
        assert first.motors_on_seen.wait(20), node.output[-2000:]
        first.close()                                  # the robot dies: every socket closed, port free
        node.wait_for_line("lost", 10)
        with RecordingUrbiServer("readback", port=port) as second:
            assert second.motors_on_seen.wait(20), node.output[-2000:]
            signal_group(node, signal.SIGINT)
            assert_clean_stop(node, second)
            assert b"motors off;" in second.wire()
    finally:
        node.kill()
        first.close()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["int", "term"])
@pytest.mark.parametrize("delay_s", [0.0, 0.05])
def test_a_signal_during_shutdown_still_ends_with_motors_off(sig, delay_s):
    # a second signal while the first stop is writing its goodbye (or blocked writing it)
    with RecordingUrbiServer("keepalive") as server, start_aibo_node(server.port) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        signal_group(node, signal.SIGTERM)
        time.sleep(delay_s)      # the moment to hit, not synchronisation
        signal_group(node, sig)
        assert_clean_stop(node, server)


def test_oversized_and_flooded_joint_targets_are_rejected_with_short_log_lines(probe):
    from sensor_msgs.msg import JointState
    pub = probe.node.create_publisher(JointState, "joint_targets", 10)
    with RecordingUrbiServer("keepalive") as server, start_aibo_node(server.port) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        probe.spin_until(lambda: pub.get_subscription_count() > 0, 10, "aibo_node subscribed")
        for i in range(200):                           # a flood, every name different, some 1 MB long
            name = ("x" * 1_000_000 if i % 50 == 0 else f"bad_joint_{i}") + "; motors off"
            pub.publish(JointState(name=[name], position=[0.0]))
        node.wait_for_line("unknown joint", 10)
        time.sleep(1.0)   # the flood's tail arrives (a window, not synchronisation)
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)
    warned = [ln for ln in node.output.splitlines() if "unknown joint" in ln]
    assert 1 <= len(warned) <= UNKNOWN_NAMES_KEPT, len(warned)   # each new name once, at most the ones kept
    assert max(len(ln) for ln in node.output.splitlines()) < 1000
    assert b"bad_joint" not in server.wire() and b"xxxx" not in server.wire()


def test_no_new_targets_stops_the_frames_and_new_targets_resume_them(probe):
    # the CPG node is gone: the bridge stops sending frames after targets_timeout_s (the servos hold the last ones)
    from sensor_msgs.msg import JointState
    from cpg_core import load_robot_profile
    profile = load_robot_profile("aibo_ers7")
    stance = JointState(name=list(profile.joint_names), position=((profile.lower + profile.upper) / 2).tolist())
    pub = probe.node.create_publisher(JointState, "joint_targets", 10)
    frames = lambda: server.wire().count(b"legLF1.val =")   # noqa: E731
    with RecordingUrbiServer("keepalive") as server, start_aibo_node(server.port, targets_timeout_s=0.3) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        probe.spin_until(lambda: pub.get_subscription_count() > 0, 10, "aibo_node subscribed")
        deadline = time.monotonic() + 10
        while frames() < 20:                           # a CPG publishing at 50 Hz
            assert time.monotonic() < deadline, node.output[-2000:]
            pub.publish(stance)
            probe.spin_for(0.02)
        node.wait_for_line("no joint_targets for 0.3 s", 5)
        held = frames()
        time.sleep(1.0)                                # a window in which no frame may be written
        assert frames() == held, (held, frames())
        pub.publish(stance)
        wait_for(lambda: frames() > held, 5, "frames after new targets")
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)
