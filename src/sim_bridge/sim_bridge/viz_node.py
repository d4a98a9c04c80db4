"""viz_node: what RViz needs from the simulator besides robot_state_publisher (started by cpg_bringup view.launch.py).

- `foot_contact_markers` (visualization_msgs/MarkerArray): one sphere per foot, in the link that carries the foot
  ball (read from the URDF), green on the ground and grey in the air, from `foot_contacts`.
- `/tf` (tf2_msgs/TFMessage) from `odom`: odom -> base_link (the odometry pose) and base_link -> the URDF's root link
  (identity: sim_node's odometry pose is that link's frame), so RViz can place the robot model and the odometry
  trail in the `odom` frame. tf2_msgs ships with every ROS 2 install; without it (the PyPI wheels) the node says so
  and publishes the markers only.
Parameters: config/viz_node.yaml.
"""
from __future__ import annotations

from cpg_node_kit.stop import STOP

STOP.install()   # before the slow imports: a Ctrl-C from here on is a clean stop (cpg_node_kit.stop)

import xml.etree.ElementTree as ET  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Optional, Sequence  # noqa: E402

from geometry_msgs.msg import TransformStamped  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import qos_profile_sensor_data  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from visualization_msgs.msg import Marker, MarkerArray  # noqa: E402

from cpg_core.errors import CpgConfigError  # noqa: E402
from cpg_core.profile import RobotProfile, load_robot_profile  # noqa: E402
from cpg_node_kit.main import run_node  # noqa: E402
from cpg_node_kit.parameters import declare_parameters  # noqa: E402

from .robot_model import robot_urdf, sim_model  # noqa: E402

NODE_NAME = "viz_node"
PARAMS_FILE = "viz_node.yaml"


@dataclass(frozen=True)
class FootBall:
    """A foot contact's marker: the `foot_contacts` name, the link carrying the ball, its centre there, radius."""
    name: str
    frame_id: str
    centre: tuple[float, float, float]
    radius: float


def _attr(element: ET.Element | None, name: str, where: str) -> str:
    """An attribute the URDF must have (CpgConfigError naming where it is missing)."""
    value = None if element is None else element.get(name)
    if value is None:
        raise CpgConfigError(f"urdf {where}", f"no {name}", f"a {name} attribute")
    return value


def foot_balls(profile: RobotProfile, urdf: Path, foot_links: dict[str, str] | None = None) -> list[FootBall]:
    """Each leg's foot ball from the URDF: the sphere collision of the leg's foot link (the profile's
    ``simulation.foot_links``, as the simulator uses them) or else of the knee (j3) joint's child link."""
    root = ET.parse(urdf).getroot()
    joints = {j.get("name"): j for j in root.iter("joint")}
    links = {link.get("name"): link for link in root.iter("link")}
    balls = []
    for leg in profile.legs:
        if foot_links is not None:
            link_name = foot_links[leg]
            if link_name not in links:
                raise CpgConfigError(f"profile simulation.foot_links.{leg}", link_name, f"a link of {urdf}")
        else:
            knee = profile.joint(leg, "j3").name
            if knee not in joints:
                raise CpgConfigError("urdf joint", knee, f"a joint of {urdf}")
            link_name = _attr(joints[knee].find("child"), "link", f"joint {knee} child")
        sphere = next((c for c in links[link_name].iter("collision") if c.find("geometry/sphere") is not None), None)
        if sphere is None:
            raise CpgConfigError(f"urdf link {link_name}", "no sphere collision", "the foot ball of the leg")
        origin = sphere.find("origin")
        x, y, z = (float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split())
        radius = float(_attr(sphere.find("geometry/sphere"), "radius", f"link {link_name} sphere"))
        balls.append(FootBall(f"{leg.lower()}_foot", link_name, (x, y, z), radius))
    return balls


def root_link(urdf: Path) -> str:
    """The URDF's root: the one link that is no joint's child."""
    root = ET.parse(urdf).getroot()
    children = {_attr(j.find("child"), "link", f"joint {j.get('name')} child") for j in root.iter("joint")}
    roots = [_attr(link, "name", "link") for link in root.iter("link") if link.get("name") not in children]
    if len(roots) != 1:
        raise CpgConfigError("urdf root links", roots, f"exactly one in {urdf}")
    return roots[0]


def contact_markers(msg: JointState, balls: Sequence[FootBall], scale: float, contact_rgba: Sequence[float],
                    swing_rgba: Sequence[float]) -> MarkerArray:
    """One sphere per foot named in `msg` (position > 0.5: on the ground); unknown names are skipped."""
    by_name = {b.name: (k, b) for k, b in enumerate(balls)}
    out = MarkerArray()
    for name, value in zip(msg.name, msg.position):
        if name not in by_name:
            continue
        k, ball = by_name[name]
        m = Marker(ns="foot_contacts", id=k, type=Marker.SPHERE, action=Marker.ADD)
        m.header.frame_id = ball.frame_id
        m.header.stamp = msg.header.stamp
        m.pose.position.x, m.pose.position.y, m.pose.position.z = ball.centre
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = m.scale.z = scale * ball.radius
        m.color.r, m.color.g, m.color.b, m.color.a = (float(c) for c in (contact_rgba if value > 0.5 else swing_rgba))
        out.markers.append(m)
    return out


def odom_transforms(msg: Odometry, urdf_root: str) -> list[TransformStamped]:
    """odom -> base_link from the odometry pose, and base_link -> the URDF root (identity) if they differ."""
    pose = TransformStamped()
    pose.header = msg.header
    pose.child_frame_id = msg.child_frame_id
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    pose.transform.translation.x, pose.transform.translation.y, pose.transform.translation.z = p.x, p.y, p.z
    pose.transform.rotation = q
    if msg.child_frame_id == urdf_root:
        return [pose]
    link = TransformStamped()
    link.header.stamp = msg.header.stamp
    link.header.frame_id = msg.child_frame_id
    link.child_frame_id = urdf_root
    link.transform.rotation.w = 1.0
    return [pose, link]


class VizNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p = declare_parameters(self, PARAMS_FILE)
        profile = load_robot_profile(p["profile"])
        urdf = robot_urdf(profile)
        self.balls = foot_balls(profile, urdf, sim_model(profile).foot_links)
        self.root = root_link(urdf)
        self.scale = float(p["marker_scale"])
        self.colours = (list(p["contact_rgba"]), list(p["swing_rgba"]))
        self.pub_markers = self.create_publisher(MarkerArray, "foot_contact_markers", 10)
        self.create_subscription(JointState, "foot_contacts", self.on_contacts, qos_profile_sensor_data)
        self.pub_tf = None
        if p["publish_tf"]:
            try:
                from tf2_msgs.msg import TFMessage
            except ImportError:
                self.get_logger().warn("tf2_msgs is not installed (every ROS 2 install has it; the PyPI wheels do "
                                       "not): no /tf, only foot_contact_markers")
            else:
                self._TFMessage = TFMessage
                self.pub_tf = self.create_publisher(TFMessage, "/tf", 100)
                self.create_subscription(Odometry, "odom", self.on_odom, qos_profile_sensor_data)
        self.get_logger().info(f"viz_node ready: {len(self.balls)} foot markers from {urdf}"
                               + (f", /tf odom -> base_link -> {self.root}" if self.pub_tf else ""))

    def on_contacts(self, msg: JointState) -> None:
        self.pub_markers.publish(contact_markers(msg, self.balls, self.scale, *self.colours))

    def on_odom(self, msg: Odometry) -> None:
        if self.pub_tf is not None:
            self.pub_tf.publish(self._TFMessage(transforms=odom_transforms(msg, self.root)))


def main(args: Optional[list[str]] = None) -> int:
    return run_node(NODE_NAME, VizNode, args=args)
