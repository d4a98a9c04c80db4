"""aibo_node's sensor messages, laid out as sim_node's (sim_bridge.ros_messages and sim_bridge.imu) so a consumer
cannot tell the bridges apart by format.

- ``imu`` (sensor_msgs/Imu, REP 145) in the trunk frame (``base_frame_id``, base_link: x forward, y left, z up):
  linear_acceleration = specific force in m/s^2, gravity included (+9.81 on z standing still), covariance the
  accelerometer's noise variance on the diagonal. The ERS-7 has no gyroscope and no orientation estimate: both
  are marked unavailable with covariance[0] = -1 (REP 145) and their values stay at the message defaults.
- ``foot_contacts`` (sensor_msgs/JointState): one entry per foot ``<leg>_foot`` in the profile's leg order,
  position 1.0 pressed / 0.0 released, velocity empty, header frame_id empty, as sim_node's. effort (the
  simulator's normal force) is EMPTY: a paw switch measures no force, and an empty JointState array is that
  message's way of saying "not measured" (a NaN would be a value no consumer can use).
"""
from __future__ import annotations

from typing import Sequence

from builtin_interfaces.msg import Time
from sensor_msgs.msg import Imu, JointState

UNAVAILABLE = -1.0    # REP 145: covariance[0] = -1 marks a field the sensor does not provide


def foot_names(legs: Sequence[str]) -> list[str]:
    """The feet's JointState names, as sim_node names them: ``lf_foot``, ... in the profile's leg order."""
    return [f"{leg.lower()}_foot" for leg in legs]


def foot_contacts(stamp: Time, names: Sequence[str], pressed: Sequence[bool]) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp
    msg.name = list(names)
    msg.position = [1.0 if p else 0.0 for p in pressed]
    return msg


def imu(stamp: Time, frame_id: str, linear_acceleration: Sequence[float], accel_noise_mps2: float) -> Imu:
    msg = Imu()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    a = msg.linear_acceleration
    a.x, a.y, a.z = (float(v) for v in linear_acceleration)
    var = float(accel_noise_mps2) ** 2
    msg.linear_acceleration_covariance = [var, 0.0, 0.0, 0.0, var, 0.0, 0.0, 0.0, var]
    msg.orientation_covariance[0] = UNAVAILABLE
    msg.angular_velocity_covariance[0] = UNAVAILABLE
    return msg
