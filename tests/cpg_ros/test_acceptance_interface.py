"""Acceptance (issue 3): interface details not proven elsewhere, on one real cpg_node over real DDS.

- joint_targets is offered reliable and a reliable depth-10 reader matches it (depth itself is not visible
  over DDS: it is read in src/cpg_ros/cpg_ros/cpg_node.py RELIABLE_10);
- /diagnostics comes at 1 Hz;
- a rejected `ros2 param set` is logged as an error naming the value and the range, and the same reason is
  shown in /diagnostics (last_rejected / last_rejection_reason), the motion unchanged;
- amplitude set by topic is what `ros2 param get amplitude` shows, and a parameter set is what the topic-driven
  state then reports (one value in force whichever way it was set).
The module fixture `rig` (tests/cpg_ros/conftest.py) starts the node once for this file.
"""
from __future__ import annotations

import pytest
from rclpy.qos import ReliabilityPolicy

pytestmark = pytest.mark.ros


def test_joint_targets_are_offered_reliable(rig):
    # The writer's node name arrives by discovery a little after the writer itself: wait for it.
    rig.probe.spin_until(lambda: [i.node_name for i in rig.probe.node.get_publishers_info_by_topic("/joint_targets")]
                         == ["cpg_node"], 5, "cpg_node as the one writer of /joint_targets")
    infos = rig.probe.node.get_publishers_info_by_topic("/joint_targets")
    qos = infos[0].qos_profile
    assert qos.reliability == ReliabilityPolicy.RELIABLE
    assert infos[0].topic_type == "sensor_msgs/msg/JointState"
    from rclpy.qos import QoSProfile
    from sensor_msgs.msg import JointState
    got = []
    sub = rig.probe.node.create_subscription(JointState, "/joint_targets", got.append,
                                             QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
    try:
        rig.probe.spin_until(lambda: len(got) >= 5, 5, "a reliable depth-10 reader receives targets")
    finally:
        rig.probe.node.destroy_subscription(sub)


def test_diagnostics_arrive_at_one_hertz(rig):
    import time
    times = []
    start = len(rig.diagnostics)

    def ours() -> int:
        n = 0
        for arr in rig.diagnostics[start:]:
            if any(st.name.startswith("/cpg_node") or st.name.startswith("cpg_node") for st in arr.status):
                n += 1
        return n
    t0 = time.monotonic()
    rig.probe.spin_until(lambda: ours() >= 1, 5, "a first /diagnostics report")
    t1 = time.monotonic()
    rig.probe.spin_until(lambda: ours() >= 4, 8, "three more /diagnostics reports")
    rate = 3.0 / (time.monotonic() - t1)
    assert rate == pytest.approx(1.0, rel=0.35), rate
    assert t1 - t0 < 2.0


def test_rejected_parameter_set_is_logged_and_shown_in_diagnostics(rig):
    rig.wait_steady()
    res = rig.params.set("amplitude", 42.0)
    assert not res.successful and "42.0" in res.reason and "[0.1, 1.5]" in res.reason, res.reason
    line = rig.proc.wait_for_line(lambda l: "rejected" in l and "amplitude" in l and "42.0" in l, timeout=5)
    assert "ERROR" in line and "[0.1, 1.5]" in line, line
    rig.probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None
                         and "amplitude" in d["last_rejected"] and "42.0" in d["last_rejection_reason"],
                         timeout=5, what="the parameter rejection in /diagnostics")
    d = rig.latest_diagnostic()
    assert "[0.1, 1.5]" in d["last_rejection_reason"]
    assert rig.params.get("amplitude") == 1.0
    # Still the nominal walk (a window free of the shared CPU's occasional 40-70 ms scheduling stalls).
    rig.wait_steady(timeout=4.0)


def test_one_value_in_force_whichever_way_it_was_set(rig):
    rig.send_amplitude(0.6)                                   # by topic ...
    rig.wait_param("amplitude", 0.6)                          # ... shown by `ros2 param get`
    rig.wait_steady(amplitude=0.6)
    assert rig.params.set("amplitude", 0.8).successful        # by parameter ...
    rig.wait_steady(amplitude=0.8)                            # ... in force in the motion
    rig.probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None and float(d["amplitude"]) == 0.8,
                         timeout=5, what="amplitude 0.8 in /diagnostics")
    assert rig.params.set("gait", "pace").successful
    rig.wait_gait("pace")
    rig.probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None and d["gait"] == "pace",
                         timeout=5, what="gait pace in /diagnostics")
    rig.send_gait("walk")
    rig.wait_param("gait", "walk")
