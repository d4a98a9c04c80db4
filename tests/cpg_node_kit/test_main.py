"""cpg_node_kit.main.run_node, in a process of its own (it owns rclpy's init/shutdown and the stop signals)."""
from __future__ import annotations

import os
import subprocess
import sys

SCRIPT = """
import gc, os, signal
from rclpy.node import Node
from cpg_node_kit.main import run_node

def start(node):
    print("frozen objects", gc.get_freeze_count(), flush=True)
    os.kill(os.getpid(), signal.SIGINT)   # a user's Ctrl-C: run_node stops cleanly

raise SystemExit(run_node("kit_probe", lambda: Node("kit_probe"), start=start))
"""


def test_start_up_objects_are_frozen_out_of_the_collector_and_ctrl_c_exits_0():
    env = {**os.environ, "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    out = subprocess.run([sys.executable, "-c", "from cpg_node_kit.stop import STOP; STOP.install()\n" + SCRIPT],
                         env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    frozen = int(out.stdout.split("frozen objects")[1].split()[0])
    assert frozen > 10_000, out.stdout        # rclpy, numpy and the node: tens of thousands of objects
