"""Acceptance (issue 5): servo torque limit, the URDF installed for other tools, headless 1 kHz defaults, and
unknown target names warned ONCE by a real sim_node process.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile
from sim_bridge.physics import AiboSim, find_urdf
from support.processes import NodeProcess

PROFILE = load_robot_profile("aibo_ers7")
pytestmark = pytest.mark.sim


def test_urdf_is_installed_in_the_share_folder_with_the_profile_joints():
    urdf = Path(get_package_share_directory("sim_bridge")) / "urdf" / "aibo_ers7.urdf"
    assert urdf.is_file()
    assert find_urdf("aibo_ers7.urdf").resolve() == urdf.resolve()
    root = ET.parse(urdf).getroot()
    names = [j.get("name") for j in root.findall("joint") if j.get("type") == "revolute"]
    assert tuple(names) == PROFILE.joint_names
    masses = [float(link.find("inertial/mass").get("value")) for link in root.findall("link")
              if link.find("inertial/mass") is not None]
    assert 1.5 < sum(masses) < 1.7                                    # about 1.6 kg, head and tail included
    assert all(link.find("collision") is None or link.find("collision/geometry")[0].tag in ("box", "sphere",
               "cylinder", "capsule") for link in root.findall("link"))   # primitive collision shapes only


def test_servo_torque_never_exceeds_the_configured_limit_and_does_reach_it():
    limit = load_yaml("sim_physics.yaml")["servo"]["torque_limit_nm"]
    with AiboSim(profile="aibo_ers7", config="sim_physics.yaml", gui=False) as sim:
        assert sim.torque_limit_nm == limit
        sim.reset()
        q = sim.stand_pose()
        sim.set_targets(q)
        sim.step(300)
        # Push every knee hard toward the ground while standing: the servos stall on the robot's weight.
        knee = np.array([j.role == "j3" for j in PROFILE.joints])
        sim.set_targets(np.where(knee, PROFILE.lower, q))
        peak = np.zeros(12)
        for _ in range(400):
            sim.step()
            peak = np.maximum(peak, np.abs(sim.joint_states()[2]))
        assert np.all(peak <= limit * 1.001), peak
        assert peak.max() >= 0.95 * limit, peak                       # the limit, not the P gain, bounded it
    with AiboSim(profile="aibo_ers7", config="sim_physics.yaml", gui=False, torque_limit_nm=0.2) as weak:
        weak.reset()
        q = weak.stand_pose()
        weak.set_targets(q)
        peak = 0.0
        for _ in range(300):
            weak.step()
            peak = max(peak, float(np.max(np.abs(weak.joint_states()[2]))))
        assert peak <= 0.2 * 1.001, peak


def test_sim_node_defaults_are_headless_at_1khz():
    node_cfg = load_yaml("sim_node.yaml")
    params = next(iter(node_cfg.values()))["ros__parameters"]
    assert params["gui"] is False
    assert load_yaml("sim_physics.yaml")["physics"]["timestep_s"] == 0.001


def test_unknown_target_names_are_warned_once_and_ignored(probe):
    names = list(PROFILE.joint_names)
    pose = np.tile(np.radians([0.0, 8.0, 30.0]), 4)
    diag: dict = {}

    def on_diag(msg):
        for st in msg.status:
            diag.update({kv.key: kv.value for kv in st.values})
    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    states: list = []
    probe.node.create_subscription(JointState, "joint_states", states.append, 10)
    pub = probe.node.create_publisher(JointState, "joint_targets", 10)
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-p", "diagnostics_period_s:=0.1"]) as sim:
        sim.wait_for_line("sim_node ready", timeout=30)
        probe.spin_until(lambda: pub.get_subscription_count() > 0 and states, 20, "sim_node up")
        target = pose.copy()
        target[0] = 0.2
        sent = [0]

        def publish() -> None:   # a stream of targets with an extra name, until the node has reported it
            msg = JointState()
            msg.name = names + ["tail_pan"]
            msg.position = [float(p) for p in target] + [1.0 + sent[0]]
            pub.publish(msg)
            sent[0] += 1
        probe.publish_until(publish, lambda: sent[0] >= 20 and "tail_pan" in diag.get("unknown_joint_names", ""),
                            20, "unknown name in diagnostics")
        probe.spin_until(lambda: abs(dict(zip(states[-1].name, states[-1].position))[names[0]] - 0.2) < 0.03, 5,
                         "the known joints applied")
        assert sim.interrupt() == 0
    warnings = [l for l in sim.output.splitlines() if "unknown joint 'tail_pan'" in l]
    assert len(warnings) == 1, warnings


def test_every_link_inertia_is_physical():
    """Positive definite, principal moments obeying the triangle inequality (a real rigid body's inertia)."""
    root = ET.parse(find_urdf("aibo_ers7.urdf")).getroot()
    checked = 0
    for link in root.findall("link"):
        inertia = link.find("inertial/inertia")
        if inertia is None:
            continue
        g = {k: float(inertia.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        m = np.array([[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]], [g["ixz"], g["iyz"], g["izz"]]])
        p = np.sort(np.linalg.eigvalsh(m))
        assert p[0] > 0, (link.get("name"), p)
        assert p[0] + p[1] >= p[2] * (1 - 1e-9), (link.get("name"), p)
        checked += 1
    assert checked >= 13                                   # trunk + 12 leg links
