"""`gait: auto` through a real cpg_node: a cmd_vel stream's speed picks walk or trot (issue 10's option).

cpg_node alone over real DDS (the gait it runs is in /diagnostics; no simulator needed for the choice). The
speeds are sim_feet's measured ranges (config/speed_map_sim_feet.yaml): walk up to about 0.28 m/s, trot to 0.40.
"""
from __future__ import annotations

import pytest

from support.cpg_rig import CpgRig, start_cpg_node
from support.rosgraph import Probe

pytestmark = pytest.mark.timeout(120)


@pytest.fixture(scope="module")
def rig():
    proc = start_cpg_node("-p", "mapping:=sim_feet", "-p", "gait:=auto", "-p", "feedback:=none")
    probe = Probe(name="auto_gait_test_probe")
    try:
        from geometry_msgs.msg import Twist
        r = CpgRig(proc, probe)
        r.cmd_vel_pub = probe.node.create_publisher(Twist, "cmd_vel", 10)
        yield r
    finally:
        probe.close()
        code = proc.interrupt()
        assert code == 0, f"cpg_node exited with {code} on Ctrl-C:\n{proc.output[-3000:]}"


def stream(rig: CpgRig, speed: float, until, what: str, timeout: float = 15.0) -> None:
    """Publish cmd_vel at 50 Hz, as a teleop does, until /diagnostics shows `until(diagnostic)`."""
    from geometry_msgs.msg import Twist
    msg = Twist()
    msg.linear.x = speed

    def seen() -> bool:
        d = rig.latest_diagnostic()
        return d is not None and until(d)
    rig.diagnostics.clear()
    rig.probe.publish_until(lambda: rig.cmd_vel_pub.publish(msg), seen, timeout, what)


def test_auto_starts_in_the_slowest_gait_and_says_so(rig):
    assert rig.params.get("gait") == "auto"
    assert "auto" in rig.params.describe("gait").additional_constraints
    rig.probe.spin_until(lambda: rig.latest_diagnostic() is not None, 5, "a /diagnostics report")
    d = rig.latest_diagnostic()
    assert d["gait"] == "walk" and d["auto_gait"] == "true", d


def test_the_commanded_speed_switches_walk_to_trot_and_back_and_the_parameter_stays_auto(rig):
    stream(rig, 0.12, lambda d: d["cmd_vel_driving"] == "true" and d["gait"] == "walk", "walking at 0.12 m/s")
    stream(rig, 0.35, lambda d: d["gait"] == "trot", "auto switching to trot at 0.35 m/s")
    assert rig.params.get("gait") == "auto"          # the parameter says who chooses; /diagnostics what runs
    stream(rig, 0.10, lambda d: d["gait"] == "walk", "auto switching back to walk at 0.10 m/s")
    d = rig.latest_diagnostic()
    assert d["speed_saturation"] == "", d            # 0.10 m/s is inside the walk's range


def test_a_named_gait_ends_auto_and_a_wrong_spelling_is_refused_naming_auto(rig):
    rig.send_gait("trot")
    rig.wait_param("gait", "trot")
    stream(rig, 0.10, lambda d: d["auto_gait"] == "false" and d["gait"] == "trot", "trot kept at 0.10 m/s")
    res = rig.params.set("gait", "Auto")
    assert not res.successful and "'auto'" in res.reason, res.reason
    assert rig.params.set("gait", "auto").successful
    stream(rig, 0.10, lambda d: d["auto_gait"] == "true" and d["gait"] == "walk", "auto back on: walk")


def test_a_mapping_without_speed_maps_refuses_auto_with_the_reason():
    # mapping paper: no speed map measured for it; a namespace of its own beside the module's node
    proc = start_cpg_node("-r", "__ns:=/no_speed_map")
    probe = Probe(name="auto_gait_refusal_probe")
    try:
        rig = CpgRig(proc, probe, namespace="/no_speed_map")
        res = rig.params.set("gait", "auto")
        assert not res.successful and "speed map" in res.reason and "paper" in res.reason, res.reason
        assert rig.params.get("gait") == "walk"
    finally:
        probe.close()
        assert proc.interrupt() == 0, proc.output[-3000:]
