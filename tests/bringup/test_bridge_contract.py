"""Both bridges treat the same joint_targets the same way (the one contract, cpg_node_kit.joint_targets).

sim_node and aibo_node (against the mock URBI server) run side by side, each in its own namespace; the test sends
both the same table of messages and compares what a publisher can observe: the contract's counters on
/diagnostics, the reasons, and the warnings in the logs.
"""
from __future__ import annotations

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState

from cpg_core import load_robot_profile
from support.processes import NodeProcess

pytestmark = pytest.mark.ros

PROFILE = load_robot_profile("aibo_ers7")
NAMES = list(PROFILE.joint_names)
STANCE = [0.5 * (lo + hi) for lo, hi in zip(PROFILE.lower, PROFILE.upper)]
CONTRACT_KEYS = ("targets_accepted", "rejected_total", "rejected_length", "rejected_non_finite", "rejected_duplicate",
                 "rejected_empty", "unknown_joint_name_occurrences", "unknown_joint_names", "clamped_joints_total")

# (names, positions, velocities): what each tells the contract
TABLE = [
    (NAMES, STANCE, []),                                                 # accepted
    (NAMES[3:6][::-1], STANCE[3:6][::-1], []),                           # a subset in another order: accepted
    (NAMES + ["tail_pan"], STANCE + [1.0], []),                          # unknown name: ignored, rest accepted
    (["tail_pan", "head_tilt"], [0.0, 0.0], []),                         # only unknown names: accepted, no joint
    (NAMES, STANCE[:11], []),                                            # length
    (NAMES, STANCE, [0.0]),                                              # velocity length
    (NAMES[:2], [math.nan, 0.0], []),                                    # non_finite
    (NAMES[:1], [0.0], [math.inf]),                                      # non_finite velocity
    ([NAMES[0], NAMES[0]], [0.0, 0.1], []),                              # duplicate
    ([], [], []),                                                        # empty
    (NAMES[:1], [1e308], []),                                            # clamped
]


def bridge_status(msg: DiagnosticArray, prefix: str) -> dict[str, str] | None:
    for st in msg.status:
        if st.name.startswith(prefix):
            return {kv.key: kv.value for kv in st.values}
    return None


def test_sim_node_and_aibo_node_apply_one_joint_targets_contract(probe):
    latest: dict[str, dict[str, str]] = {}

    def on_diag(msg: DiagnosticArray) -> None:
        for key, prefix in (("sim", "sim_bridge"), ("aibo", "aibo_bridge")):
            values = bridge_status(msg, prefix)
            if values is not None:
                latest[key] = values

    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 50)
    pubs = {key: probe.node.create_publisher(JointState, f"/{key}/joint_targets", 50) for key in ("sim", "aibo")}
    with NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0"]) as mock:
        port = int(mock.wait_for_line("mock_urbi_server listening on", 20).rsplit(":", 1)[1])
        with NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-r", "__ns:=/sim", "-p",
                                                     "diagnostics_period_s:=0.2"]) as sim, \
                NodeProcess("aibo_bridge", "aibo_node", ["--ros-args", "-r", "__ns:=/aibo", "-p", f"port:={port}",
                                                         "-p", "diagnostics_period_s:=0.2"]) as aibo:
            probe.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs.values())
                             and {"sim", "aibo"} <= set(latest), 40, "both bridges up")
            for names, positions, velocities in TABLE:
                for pub in pubs.values():
                    pub.publish(JointState(name=names, position=positions, velocity=velocities))
                probe.spin_for(0.02)
            done = lambda key: latest.get(key, {}).get("clamped_joints_total") == "1"   # noqa: E731 (the last row)
            probe.spin_until(lambda: done("sim") and done("aibo"), 20, "both bridges saw the whole table")
            probe.spin_for(0.5)   # one more diagnostics period each: the counters are final
            sim_seen = {k: latest["sim"].get(k, "0") for k in CONTRACT_KEYS}
            aibo_seen = {k: latest["aibo"].get(k, "0") for k in CONTRACT_KEYS}
            assert sim.interrupt() == 0 and aibo.interrupt() == 0
    assert sim_seen == aibo_seen, (sim_seen, aibo_seen)
    assert sim_seen["targets_accepted"] == "5" and sim_seen["rejected_total"] == "6"
    assert sim_seen["rejected_length"] == "2" and sim_seen["rejected_non_finite"] == "2"
    assert sim_seen["unknown_joint_name_occurrences"] == "3" and "'tail_pan'" in sim_seen["unknown_joint_names"]
    for out in (sim.output, aibo.output):
        assert out.count("unknown joint 'tail_pan'") == 1 and out.count("unknown joint 'head_tilt'") == 1
        assert "is outside its limits" in out and "12 names but 11 positions" in out
