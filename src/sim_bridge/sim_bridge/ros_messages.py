"""Build the simulator's ROS messages from numpy arrays: joint states, odometry (REP 105) and foot contacts.

Foot contacts are a sensor_msgs/JointState on `foot_contacts`, one entry per foot named `<leg>_foot` (lf_foot,
rf_foot, rh_foot, lh_foot, in the robot profile's leg order): position = 1.0 in contact / 0.0 in the air,
effort = normal contact force in N, velocity empty. A standard type every ROS tool can plot and record.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState


def quaternion_to_matrix(q_xyzw: Sequence[float] | np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of a unit quaternion given as x, y, z, w (PyBullet's and ROS's order)."""
    x, y, z, w = (float(c) for c in q_xyzw)
    n = x * x + y * y + z * z + w * w
    s = 2.0 / n if n > 0 else 0.0
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ])


def world_twist_to_body(q_xyzw: Sequence[float] | np.ndarray, v_world: Sequence[float] | np.ndarray,
                        w_world: Sequence[float] | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Express a world-frame linear/angular velocity in the body frame (REP 105: odom twist is in child frame)."""
    r_t = quaternion_to_matrix(q_xyzw).T
    return r_t @ np.asarray(v_world, dtype=float), r_t @ np.asarray(w_world, dtype=float)


def joint_state(stamp: Time, names: Sequence[str], position: np.ndarray, velocity: np.ndarray,
                effort: np.ndarray) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp
    msg.name = list(names)
    msg.position = position.tolist()
    msg.velocity = velocity.tolist()
    msg.effort = effort.tolist()
    return msg


def foot_contacts(stamp: Time, foot_names: Sequence[str], in_contact: np.ndarray, normal_force: np.ndarray) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp
    msg.name = list(foot_names)
    msg.position = [1.0 if c else 0.0 for c in in_contact]
    msg.effort = np.asarray(normal_force, dtype=float).tolist()
    return msg


def odometry(stamp: Time, frame_id: str, child_frame_id: str, position: Sequence[float] | np.ndarray, q_xyzw: Sequence[float] | np.ndarray,
             v_world: Sequence[float] | np.ndarray, w_world: Sequence[float] | np.ndarray) -> Odometry:
    """Trunk odometry: pose in `frame_id` (the simulator's world), twist in `child_frame_id` (the body)."""
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.child_frame_id = child_frame_id
    p = msg.pose.pose.position
    p.x, p.y, p.z = (float(c) for c in position)
    o = msg.pose.pose.orientation
    o.x, o.y, o.z, o.w = (float(c) for c in q_xyzw)
    v_body, w_body = world_twist_to_body(q_xyzw, v_world, w_world)
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    lin.x, lin.y, lin.z = (float(c) for c in v_body)
    ang.x, ang.y, ang.z = (float(c) for c in w_body)
    return msg  # covariances stay zero: this is the simulator's ground truth, not an estimate


def imu(stamp: Time, frame_id: str, q_xyzw: Sequence[float] | np.ndarray, angular_velocity: Sequence[float] | np.ndarray,
        linear_acceleration: Sequence[float] | np.ndarray, covariances: tuple[list[float], list[float], list[float]]) -> Imu:
    """sensor_msgs/Imu (REP 145): orientation, body angular velocity, body specific force, covariances."""
    msg = Imu()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    o = msg.orientation
    o.x, o.y, o.z, o.w = (float(c) for c in q_xyzw)
    w, a = msg.angular_velocity, msg.linear_acceleration
    w.x, w.y, w.z = (float(c) for c in angular_velocity)
    a.x, a.y, a.z = (float(c) for c in linear_acceleration)
    msg.orientation_covariance, msg.angular_velocity_covariance, msg.linear_acceleration_covariance = \
        (list(c) for c in covariances)
    return msg
