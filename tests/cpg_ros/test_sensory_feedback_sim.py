"""Sensory feedback through ROS: the real cpg_node and sim_node processes over DDS.

cpg_node with `sensory_feedback:=true` takes sim_node's foot_contacts and imu (its /diagnostics says both terms
are active and counts the messages), sim_node takes a push on `push`, switching the feedback off by parameter
turns both terms off, and when sim_node goes away both terms go stale (WARN) while the rhythm goes on.
"""
from __future__ import annotations

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Wrench
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from sensor_msgs.msg import JointState

from support.processes import NodeProcess

pytestmark = pytest.mark.timeout(150)


def test_cpg_node_uses_foot_contacts_and_imu_and_survives_their_loss(probe):
    diags: list[tuple[int, dict[str, str]]] = []
    state: list[JointState] = []

    def on_diag(msg: DiagnosticArray) -> None:
        for st in msg.status:
            if st.name.endswith(": CPG"):
                diags.append((st.level[0] if isinstance(st.level, bytes) else int(st.level),
                              {kv.key: kv.value for kv in st.values}))

    def last(key: str) -> str:
        return diags[-1][1].get(key, "") if diags else ""

    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    probe.node.create_subscription(JointState, "cpg/state", state.append, 50)
    push = probe.node.create_publisher(Wrench, "push", 10)
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args"]) as sim, \
            NodeProcess("cpg_ros", "cpg_node", ["--ros-args", "-p", "gait:=trot",
                                                "-p", "sensory_feedback:=true"]) as cpg:
        sim.wait_for_line("sim_node ready", timeout=60)
        cpg.wait_for_line("publishing", timeout=60)
        probe.spin_until(lambda: last("phase_feedback_state") == "active" and last("posture_reflex_state") == "active"
                         and float(last("phase_feedback_weight") or 0) > 0.5, 40,
                         "both feedback terms active on cpg_node's /diagnostics")
        assert int(last("foot_contacts_messages")) > 0 and int(last("imu_messages")) > 0
        assert last("sensory_feedback") == "true"

        # discovery of one more endpoint can take seconds on a busy 2-core machine (the other test worker)
        probe.spin_until(lambda: push.get_subscription_count() > 0, 30, "sim_node's push subscription")
        wrench = Wrench()
        wrench.force.y = 3.0
        push.publish(wrench)
        sim.wait_for_line("push: force [0.0, 3.0, 0.0] N", timeout=10)

        # off by parameter, at run time
        client = probe.node.create_client(SetParameters, "/cpg_node/set_parameters")
        request = SetParameters.Request(parameters=[Parameter(
            name="sensory_feedback", value=ParameterValue(type=ParameterType.PARAMETER_BOOL, bool_value=False))])
        assert probe.call(client, request).results[0].successful
        probe.spin_until(lambda: last("phase_feedback_state") == "off" and last("posture_reflex_state") == "off",
                         10, "both terms off")
        request.parameters[0].value.bool_value = True
        assert probe.call(client, request).results[0].successful
        probe.spin_until(lambda: last("phase_feedback_state") == "active", 10, "the phase term back on")

        # the sensors go away: both terms stale (WARN), the oscillators keep running at their frequency
        sim.interrupt()
        probe.spin_until(lambda: last("phase_feedback_state") == "stale" and last("posture_reflex_state") == "stale",
                         15, "both terms stale")
        assert diags[-1][0] == 1   # WARN
        seen = len(state)
        probe.spin_until(lambda: len(state) >= seen + 10, 10, "cpg/state after the loss")
        lf = state[-1].name.index("lf_j1_rotator")
        rates = [m.velocity[lf] for m in state[seen:]]
        # it keeps its frequency (a stall of this loaded machine clamps a tick, which only lowers the rate seen)
        assert 0.5 * 2 * math.pi * 2.0 < sum(rates) / len(rates) < 1.1 * 2 * math.pi * 2.0
        assert cpg.alive()
