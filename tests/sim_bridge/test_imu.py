"""sim_bridge.imu: the simulated trunk IMU (REP 145 conventions), without ROS."""
from __future__ import annotations

import math

import numpy as np
import pytest

from sim_bridge.imu import ImuModel, ImuNoise, rotation_quaternion

QUIET = ImuNoise(0.0, 0.0, 0.0, 0.0, 0.0, seed=1)


def test_at_rest_the_accelerometer_reads_plus_g_up_in_the_body_frame():
    imu = ImuModel(QUIET, gravity=9.81)
    level = np.array([0.0, 0.0, 0.0, 1.0])
    for t in (0.0, 0.005):
        q, w, a = imu.sample(t, level, np.zeros(3), np.zeros(3))
    assert a == pytest.approx([0.0, 0.0, 9.81]) and w == pytest.approx([0.0, 0.0, 0.0])
    pitched = rotation_quaternion(np.array([0.0, math.radians(30), 0.0]))   # nose down 30 deg (y axis)
    _, _, a = imu.sample(0.01, pitched, np.zeros(3), np.zeros(3))
    assert a == pytest.approx([-9.81 * math.sin(math.radians(30)), 0.0, 9.81 * math.cos(math.radians(30))])


def test_acceleration_and_yaw_rate_are_in_the_body_frame():
    imu = ImuModel(QUIET, gravity=9.81)
    facing_left = rotation_quaternion(np.array([0.0, 0.0, math.pi / 2]))   # body x = world y
    imu.sample(0.0, facing_left, np.zeros(3), np.zeros(3))
    _, w, a = imu.sample(0.1, facing_left, np.array([0.0, 0.2, 0.0]), np.array([0.0, 0.0, 0.5]))
    assert a == pytest.approx([2.0, 0.0, 9.81])      # 0.2 m/s in 0.1 s along world y = body forward
    assert w == pytest.approx([0.0, 0.0, 0.5])


def test_noise_bias_and_covariances():
    noise = ImuNoise(0.001, 0.01, 0.02, 0.1, 0.05, seed=3)
    imu = ImuModel(noise, gravity=9.81)
    level = np.array([0.0, 0.0, 0.0, 1.0])
    samples = [imu.sample(k * 0.005, level, np.zeros(3), np.zeros(3)) for k in range(2000)]
    gyro = np.array([s[1] for s in samples])
    assert np.mean(gyro[:, 2]) == pytest.approx(0.02, abs=0.002) and np.std(gyro[:, 2]) == pytest.approx(0.01, rel=0.1)
    yaw_end = 2 * math.atan2(samples[-1][0][2], samples[-1][0][3])
    assert yaw_end == pytest.approx(0.02 * 1999 * 0.005, abs=0.01)   # heading drifts at the gyro bias
    orientation, rate, accel = noise.covariances()
    assert orientation[0] == pytest.approx(1e-6) and rate[4] == pytest.approx(1e-4) and accel[8] == pytest.approx(0.01)
    assert all(c[0] > 0 for c in QUIET.covariances())   # never 0 (= unknown) nor -1 (= not provided)
