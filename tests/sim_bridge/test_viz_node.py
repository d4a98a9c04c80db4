"""viz_node: foot-contact markers for RViz from a real sim_node, and the odom -> base_link -> trunk transforms.

The /tf publisher needs tf2_msgs, which only a ROS install has; the transforms it would send are checked as
messages (odom_transforms), the markers end to end between real processes.
"""
from __future__ import annotations

from pathlib import Path

import pytest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from visualization_msgs.msg import MarkerArray

from cpg_core.profile import load_robot_profile
from sim_bridge.physics import find_urdf
from sim_bridge.viz_node import contact_markers, foot_balls, odom_transforms, root_link
from support.processes import NodeProcess

GREEN, GREY = [0.1, 0.8, 0.2, 0.9], [0.6, 0.6, 0.6, 0.4]


@pytest.fixture(scope="module")
def balls():
    return foot_balls(load_robot_profile("aibo_ers7"), find_urdf("aibo_ers7.urdf"))


def test_foot_balls_are_the_knee_links_spheres_from_the_urdf(balls):
    assert [b.name for b in balls] == ["lf_foot", "rf_foot", "rh_foot", "lh_foot"]
    assert [b.frame_id for b in balls] == ["lf_shank", "rf_shank", "rh_shank", "lh_shank"]
    assert all(b.centre[2] < -0.05 and 0.005 < b.radius < 0.02 for b in balls)   # at the shank's lower end
    assert root_link(find_urdf("aibo_ers7.urdf")) == "trunk"


@pytest.mark.parametrize("robot, feet", [("a1", ["FL_toe", "FR_toe", "RR_toe", "RL_toe"]),
                                         ("mini_cheetah", ["toe_fl", "toe_fr", "toe_hr", "toe_hl"])])
def test_other_robots_markers_sit_on_their_profiles_foot_links_and_rviz_gets_their_meshes(robot, feet):
    from urllib.parse import urlparse
    import xml.etree.ElementTree as ET

    from sim_bridge.robot_model import robot_description, robot_urdf, sim_model
    profile = load_robot_profile(robot)
    urdf = robot_urdf(profile)
    assert urdf.is_file() and urdf.name == f"{robot}.urdf"
    balls = foot_balls(profile, urdf, sim_model(profile).foot_links)
    assert [b.frame_id for b in balls] == feet and all(0.005 < b.radius < 0.05 for b in balls)
    # robot_state_publisher's description: every mesh an absolute file:// URI of a file that exists
    meshes = [m.get("filename") for m in ET.fromstring(robot_description(profile)).iter("mesh")]
    assert meshes and all(m.startswith("file:///") for m in meshes), meshes[:3]
    assert all(Path(urlparse(m).path).is_file() for m in meshes)


def test_markers_are_green_on_the_ground_grey_in_the_air_and_skip_unknown_names(balls):
    msg = JointState(name=["lf_foot", "rf_foot", "tail", "lh_foot"], position=[1.0, 0.0, 1.0, 1.0])
    markers = contact_markers(msg, balls, 2.0, GREEN, GREY).markers
    assert [(m.header.frame_id, m.id) for m in markers] == [("lf_shank", 0), ("rf_shank", 1), ("lh_shank", 3)]
    assert [round(m.color.g, 2) for m in markers] == [0.8, 0.6, 0.8]
    assert markers[0].scale.x == pytest.approx(2.0 * balls[0].radius)


def test_odometry_becomes_odom_to_base_link_and_base_link_to_the_urdf_root():
    odom = Odometry()
    odom.header.frame_id, odom.child_frame_id = "odom", "base_link"
    odom.pose.pose.position.x, odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = 1.5, 0.6, 0.8
    pose, link = odom_transforms(odom, "trunk")
    assert (pose.header.frame_id, pose.child_frame_id, pose.transform.translation.x) == ("odom", "base_link", 1.5)
    assert (pose.transform.rotation.z, pose.transform.rotation.w) == (0.6, 0.8)
    assert (link.header.frame_id, link.child_frame_id, link.transform.rotation.w) == ("base_link", "trunk", 1.0)
    odom.child_frame_id = "trunk"
    assert len(odom_transforms(odom, "trunk")) == 1


@pytest.mark.ros
@pytest.mark.sim
def test_viz_node_turns_sim_nodes_foot_contacts_into_markers(probe):
    got: list[MarkerArray] = []
    probe.node.create_subscription(MarkerArray, "foot_contact_markers", got.append, 10)
    with NodeProcess("sim_bridge", "viz_node") as viz, NodeProcess("sim_bridge", "sim_node") as sim:
        viz.wait_for_line("viz_node ready", 30)
        sim.wait_for_line("sim_node ready", 30)
        probe.spin_until(lambda: len(got) >= 1, 30, "foot_contact_markers from viz_node")
        # The robot is dropped onto the ground at spawn, so the first markers may show feet still in the air; once
        # it has landed and stands, every foot is on the ground and every marker turns green.
        probe.spin_until(lambda: all(m.color.g > 0.7 for m in got[-1].markers), 30,
                         "markers of a standing robot: every foot green (on the ground)")
    assert all([m.header.frame_id for m in msg.markers] == ["lf_shank", "rf_shank", "rh_shank", "lh_shank"]
               for msg in got)
