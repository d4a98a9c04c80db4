"""Helpers of the fault-injection tests: start a node, signal its process group, wait until its signal handlers
are installed, judge a stop (exit code, traceback, the recording URBI server's wire)."""
from __future__ import annotations

import os
import signal
import time

from .processes import NodeProcess


def start_aibo_node(port: int, **params) -> NodeProcess:
    args = ["--ros-args", "-p", f"port:={port}", "-p", "connect_timeout_s:=1.0"]
    for k, v in params.items():
        args += ["-p", f"{k}:={v}"]
    return NodeProcess("aibo_bridge", "aibo_node", args)


def signal_group(node: NodeProcess, sig: int) -> None:
    os.killpg(node.proc.pid, sig)


def caught_signals(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1], 16) for line in f if line.startswith("SigCgt:"))


def wait_for_signal_handlers(node: NodeProcess, timeout: float = 20.0, sig: int = signal.SIGTERM) -> None:
    """Poll /proc until the process catches `sig`: the node's handlers are installed (aibo_node: first thing
    when its module is imported; cpg_node / sim_node: SIGTERM once rclpy.init ran). Before that the interpreter
    itself is starting (the ROS wheels' bootstrapper even re-executes it) and no project code has run: a signal
    there ends a process that has touched nothing, by the default action."""
    deadline = time.monotonic() + timeout
    bit = 1 << (sig - 1)
    while True:
        if caught_signals(node.proc.pid) & bit:
            return
        assert time.monotonic() < deadline, node.output[-2000:]
        time.sleep(0.005)


def assert_clean_exit(node: NodeProcess, timeout: float = 20.0) -> None:
    code = node.proc.wait(timeout)
    node.kill()   # joins the output reader
    assert code == 0, node.output[-3000:]
    assert "Traceback" not in node.output, node.output[-3000:]


def assert_clean_stop(node: NodeProcess, server, timeout: float = 20.0) -> None:
    """Exit 0, no traceback, and the wire of `server` (a RecordingUrbiServer) does not end with the motors on."""
    assert_clean_exit(node, timeout)
    assert not server.motors_left_on(), (server.wire()[-400:], node.output[-2000:])
