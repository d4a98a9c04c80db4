"""Simulated IMU of the trunk (no ROS): what sim_node publishes on ``imu`` (sensor_msgs/Imu, REP 145).

Conventions (the aibo_node's ``imu`` follows the same, see the README's "imu" section):
- frame: the trunk frame (``base_frame_id``, base_link: x forward, y left, z up, REP 103);
- orientation: trunk in the odom/world frame, yaw drifting at the gyro's z bias (as a gyro-integrated heading);
- angular_velocity: body frame, rad/s, with white noise and a constant bias;
- linear_acceleration: body frame, m/s^2, specific force = acceleration - gravity, so +9.81 on z at rest;
- covariances: diagonal, the configured noise variances (never all zero: zero would mean "unknown").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .ros_messages import quaternion_to_matrix

MIN_VARIANCE = 1e-8   # a covariance of exactly 0 means "unknown" in sensor_msgs/Imu


@dataclass(frozen=True)
class ImuNoise:
    orientation_noise_rad: float
    gyro_noise_rad_s: float
    gyro_bias_z_rad_s: float
    accel_noise_mps2: float
    accel_bias_mps2: float
    seed: int

    def covariances(self) -> tuple[list[float], list[float], list[float]]:
        def diag(sigma: float) -> list[float]:
            v = max(sigma * sigma, MIN_VARIANCE)
            return [v, 0.0, 0.0, 0.0, v, 0.0, 0.0, 0.0, v]
        return diag(self.orientation_noise_rad), diag(self.gyro_noise_rad_s), diag(self.accel_noise_mps2)


def quaternion_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of two quaternions in x, y, z, w order."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def rotation_quaternion(v: np.ndarray) -> np.ndarray:
    """Quaternion (x, y, z, w) of the rotation vector v (rad)."""
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.array([0.0, 0.0, 0.0, 1.0])
    axis = v / angle
    return np.append(axis * np.sin(angle / 2), np.cos(angle / 2))


class ImuModel:
    """Turns the simulator's true trunk state into one noisy IMU sample per call."""

    def __init__(self, noise: ImuNoise, gravity: float) -> None:
        self.noise = noise
        self.gravity = gravity
        self._rng = np.random.default_rng(noise.seed)
        self._last: tuple[float, np.ndarray] | None = None   # (t, world linear velocity)

    def sample(self, t: float, q_xyzw: np.ndarray, v_world: np.ndarray,
               w_world: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(orientation xyzw, angular velocity body rad/s, linear acceleration body m/s^2) at time t (s)."""
        n, rng = self.noise, self._rng
        r_t = quaternion_to_matrix(q_xyzw).T
        accel_world = np.zeros(3)
        if self._last is not None and t > self._last[0]:
            accel_world = (np.asarray(v_world) - self._last[1]) / (t - self._last[0])
        self._last = (t, np.asarray(v_world, dtype=float).copy())
        specific_force = r_t @ (accel_world + np.array([0.0, 0.0, self.gravity]))
        accel = specific_force + n.accel_bias_mps2 + rng.normal(0.0, n.accel_noise_mps2, 3)
        gyro = r_t @ np.asarray(w_world, dtype=float) + np.array([0.0, 0.0, n.gyro_bias_z_rad_s]) \
            + rng.normal(0.0, n.gyro_noise_rad_s, 3)
        drift = rotation_quaternion(np.array([0.0, 0.0, n.gyro_bias_z_rad_s * t]))
        jitter = rotation_quaternion(rng.normal(0.0, n.orientation_noise_rad, 3))
        orientation = quaternion_multiply(drift, quaternion_multiply(np.asarray(q_xyzw, dtype=float), jitter))
        return orientation / np.linalg.norm(orientation), gyro, accel

    def reset(self) -> None:
        self._last = None
