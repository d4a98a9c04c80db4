"""aibo_node never leaves the robot's motors on: every run that wrote `motors on;` ends with `motors off;` on the
wire, whatever the timing of Ctrl-C / SIGTERM (single, double, during start-up, while running), and also when
the connection that switched the motors on was lost before the stop. Real process, real TCP, bytes recorded."""
import signal
import time

import pytest

from support.faults import assert_clean_stop, signal_group, start_aibo_node, wait_for_signal_handlers
from support.recording_urbi import RecordingUrbiServer


start_node = start_aibo_node


@pytest.mark.parametrize("delay_s", [0.0, 0.002, 0.01, 0.03, 0.1])
def test_ctrl_c_right_after_motors_on_reaches_the_wire_still_ends_with_motors_off(delay_s):
    with RecordingUrbiServer("keepalive") as server, start_node(server.port) as node:
        assert server.motors_on_seen.wait(20), node.output[-2000:]
        if delay_s:
            time.sleep(delay_s)          # the moment to hit, not synchronisation
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)


@pytest.mark.parametrize("delay_s", [0.0, 0.1, 0.3, 0.6, 0.9])
def test_ctrl_c_at_any_moment_of_start_up_exits_cleanly_and_leaves_no_motor_on(delay_s):
    with RecordingUrbiServer("keepalive") as server, start_node(server.port) as node:
        wait_for_signal_handlers(node)
        time.sleep(delay_s)              # somewhere in the imports / rclpy.init / construction / connecting
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)


@pytest.mark.parametrize("signals", [(signal.SIGINT, signal.SIGINT), (signal.SIGINT, signal.SIGTERM),
                                     (signal.SIGTERM, signal.SIGTERM), (signal.SIGINT, signal.SIGINT,
                                                                        signal.SIGINT)],
                         ids=["int-int", "int-term", "term-term", "int-int-int"])
def test_repeated_signals_10_ms_apart_on_a_running_node_still_switch_the_motors_off(signals):
    with RecordingUrbiServer("keepalive") as server, start_node(server.port) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        deadline = time.monotonic() + 5
        while b"legLF1" not in server.wire():       # streaming / running
            assert time.monotonic() < deadline, server.wire()[-400:]
            time.sleep(0.01)
        for sig in signals:
            signal_group(node, sig)
            time.sleep(0.01)
        assert_clean_stop(node, server)
        assert node.output.count("motors off") >= 1


def test_sigterm_on_a_running_node_switches_the_motors_off():
    with RecordingUrbiServer("keepalive") as server, start_node(server.port) as node:
        node.wait_for_line("connected to 127.0.0.1", 20)
        signal_group(node, signal.SIGTERM)
        assert_clean_stop(node, server)


def test_motors_off_on_a_last_connection_when_the_link_that_switched_them_on_was_lost():
    with RecordingUrbiServer("close_after_motors_on") as server, start_node(server.port) as node:
        assert server.motors_on_seen.wait(20), node.output[-2000:]
        node.wait_for_line("lost", 10)               # the bridge saw the drop and is backing off
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)
        assert server.connection_count() >= 2        # the goodbye went out on a connection of its own
        assert "motors off sent on a last connection" in node.output


def test_a_signal_before_any_connection_exits_cleanly_without_writing_anything():
    with RecordingUrbiServer("silent") as server, start_node(server.port) as node:
        deadline = time.monotonic() + 20
        while server.connection_count() == 0:
            assert time.monotonic() < deadline, node.output[-2000:]
            time.sleep(0.01)
        signal_group(node, signal.SIGINT)
        assert_clean_stop(node, server)
        assert b"motors on;" not in server.wire()
