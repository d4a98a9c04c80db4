"""Acceptance (issue 4): exponential reconnect back-off up to its cap from a robot that is not there yet,
the outage reported on /diagnostics, and the optional `motors off` on shutdown.

Real aibo_node processes over real TCP on loopback against the mock URBI server.
"""
import re
import socket
import time

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile

from aibo_bridge.mock_server import ServerThread
from support.processes import NodeProcess

pytestmark = [pytest.mark.ros, pytest.mark.realtime]

DEVICES = [j.urbi.device for j in load_robot_profile("aibo_ers7").joints]


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def link_status(probe):
    latest = {}

    def on_diag(msg):
        for st in msg.status:
            if st.name == "aibo_bridge: URBI link":
                latest.update(level=st.level, message=st.message, **{kv.key: kv.value for kv in st.values})
    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    return latest


def test_refused_at_start_backs_off_exponentially_to_the_cap_then_connects(probe):
    port = free_port()                                         # nothing listens there (yet)
    status = link_status(probe)
    args = ["--ros-args", "-p", f"port:={port}", "-p", "reconnect_backoff_initial_s:=0.1",
            "-p", "reconnect_backoff_max_s:=0.4", "-p", "reject_log_period_s:=0.0", "-p", "diagnostics_period_s:=0.2"]
    with NodeProcess("aibo_bridge", "aibo_node", args) as node:
        # 0.1 -> 0.2 -> 0.4 -> 0.4 (doubling, capped), each a refused connect, never a crash.
        node.wait_for_line(lambda _: len(re.findall(r"retrying in \d\.\d\d s", node.output)) >= 5, 15)
        delays = [float(x) for x in re.findall(r"retrying in (\d\.\d\d) s", node.output)]
        assert delays[:5] == [0.1, 0.2, 0.4, 0.4, 0.4], delays
        assert "Connection refused" in node.output and node.alive()
        probe.spin_until(lambda: status.get("connected") == "false" and "retrying in" in status.get("message", ""),
                         10, "the outage on /diagnostics")
        assert status["level"] == DiagnosticStatus.ERROR
        assert f"127.0.0.1:{port}" in status["last_error"]
        with ServerThread(load_yaml("mock_urbi_server.yaml"), port=port):
            node.wait_for_line("connected to 127.0.0.1", 10)
            probe.spin_until(lambda: status.get("connected") == "true" and status.get("connections") == "1", 10,
                             "connected on /diagnostics")
            assert node.interrupt() == 0
    assert "Traceback" not in node.output


def test_motors_stay_on_at_shutdown_when_asked_and_streams_stop(probe):
    with ServerThread(load_yaml("mock_urbi_server.yaml"), port=0) as srv:
        args = ["--ros-args", "-p", f"port:={srv.port}", "-p", "motors_off_on_shutdown:=false"]
        with NodeProcess("aibo_bridge", "aibo_node", args) as node:
            node.wait_for_line("connected to 127.0.0.1", 15)
            deadline = time.monotonic() + 5
            while srv.call(lambda s: sum(len(c.session.loops) for c in s.clients)) == 0:
                assert time.monotonic() < deadline, "no read-back stream started"
                probe.spin_for(0.05)
            assert srv.call(lambda s: [s.world.devices[d].load for d in DEVICES]) == [1.0] * 12
            assert node.interrupt() == 0
        assert "motors off" not in node.output.split("URBI link closed")[-1].split("\n")[0]
        assert srv.call(lambda s: [s.world.devices[d].load for d in DEVICES]) == [1.0] * 12   # still powered
        assert srv.call(lambda s: sum(len(c.session.loops) for c in s.clients)) == 0            # streams stopped
