"""cmd_vel through ROS: cpg_node and sim_node as separate processes, a Twist stream from the test like a teleop.

One graph for the module (start-up is the expensive part); each test drives a few seconds and resets the robot.
The numbers the issue asks for (tracking over 20 s, friction sweeps, square path) are in
benchmarks/bench_steering.py; here each behaviour is shown with bounds that fail if it is broken.
"""
from __future__ import annotations

import math

import pytest

from cmd_vel_rig import CmdVelRig, planar

pytestmark = pytest.mark.timeout(240)

SETTLE_S = 2.0        # start of a drive (stance -> gait, heading loop settling): not judged


@pytest.fixture(scope="module")
def rig():
    with CmdVelRig(cpg_args=["-p", "gait:=walk", "-p", "mapping:=sim_tuned"], name="test_cmd_vel") as r:
        r.reset()
        yield r
        assert r.alive(), r.sim.output[-2000:] + r.cpg.output[-2000:]


def judged_drive(rig: CmdVelRig, v: float, w: float, seconds: float) -> dict[str, float]:
    rig.drive(v, w, SETTLE_S)
    t0 = rig.now()
    rig.drive(v, w, seconds)
    result = planar(rig.odom_since(t0))
    rig.reset()
    return result


def test_forward_command_walks_at_the_commanded_speed_and_holds_the_heading(rig):
    m = judged_drive(rig, 0.2, 0.0, 5.0)
    assert 0.12 < m["speed_mps"] < 0.28, m      # the benchmark measures +-15 % over 20 s
    # A loop of the wrong sign or without feedback runs away (measured: 180 deg in 5 s); held, it stays within a
    # few degrees, but a walk yaw burst has taken it to 15.7 deg once (a clean-clone CI run): 30 deg still fails
    # the runaway six times over (the benchmark compares it with open loop over 10 s and three frictions).
    assert abs(math.degrees(m["heading_change_rad"])) < 30.0, m
    assert rig.diagnostics and rig.diagnostics[-1]["feedback"] == "imu"
    assert any(d["feedback_state"] == "closed loop" for d in rig.diagnostics[-3:])


# At 0.25 m/s (the walk's slowest speed is 0.22 m/s) and 0.2 rad/s: inside what the walk can turn (about
# 0.4 rad/s at its largest differential), so the loop has authority to spare. At 0.3 rad/s it runs near that
# limit and one CI run with the other test worker busy turned at 0.15; the limits are bench_steering's.
@pytest.mark.parametrize("w", [0.2, -0.2])
def test_yaw_rate_command_turns_the_right_way_at_about_the_rate(rig, w):
    m = judged_drive(rig, 0.25, w, 5.0)
    assert math.copysign(1.0, m["yaw_rate_rad_s"]) == math.copysign(1.0, w), m
    assert abs(m["yaw_rate_rad_s"] - w) < 0.5 * abs(w), m


def test_losing_the_cmd_vel_stream_stops_within_the_timeout_plus_a_cycle(rig):
    rig.drive(0.2, 0.0, SETTLE_S)
    assert rig.amplitude[-1][1] > 1.0               # walking: J1 amplitude near R_ref = 2
    last_command = rig.now()
    rig.silence(2.0)
    stopped = [t for t, r in rig.amplitude if t > last_command and r < 0.1 * 2.0]
    assert stopped, f"still swinging 2 s after the last cmd_vel: {rig.amplitude[-5:]}"
    # timeout 0.5 s + one 0.5 s cycle, +0.3 s for the 10 Hz stream's phase and the state topic's period
    assert stopped[0] - last_command < 0.5 + 0.5 + 0.3, stopped[0] - last_command
    tail = planar(rig.odom_since(rig.now() - 0.5))
    assert abs(tail["speed_mps"]) < 0.03, tail
    assert int(rig.diagnostics[-1]["cmd_vel_timeouts_total"]) >= 1
    rig.reset()


def test_bad_twist_is_rejected_with_the_reason_and_the_motion_goes_on(rig):
    rig.drive(0.2, 0.0, SETTLE_S)
    for bad, expected in (((0.2, 0.0, 0.15), "linear.y = 0.15"), ((float("nan"), 0.0, 0.0), "linear.x = nan")):
        rig.publish(bad[0], bad[1], linear_y=bad[2])
        # the good stream goes on; /diagnostics (once a second) names the last rejected command
        end = rig.now() + 1.5
        while rig.now() < end and not (rig.diagnostics and expected in rig.diagnostics[-1]["last_rejection_reason"]):
            rig.drive(0.2, 0.0, 0.1)
        reason = rig.diagnostics[-1]["last_rejection_reason"]
        assert expected in reason, reason
    assert "side-stepping" in {d["last_rejection_reason"] for d in rig.diagnostics if "linear.y" in
                               d["last_rejection_reason"]}.pop()
    assert rig.amplitude[-1][1] > 1.0 and rig.diagnostics[-1]["cmd_vel_driving"] == "true"
    rig.reset()


def test_frequency_topic_is_refused_while_cmd_vel_drives(rig):
    from std_msgs.msg import Float64
    pub = rig.node.create_publisher(Float64, "cpg/frequency", 10)
    rig.drive(0.2, 0.0, 1.0)
    pub.publish(Float64(data=1.0))
    rig.drive(0.2, 0.0, 1.5)
    rig.spin_until(lambda: "cmd_vel drives" in rig.diagnostics[-1]["last_rejection_reason"], 5,
                   "the refusal of cpg/frequency on /diagnostics")
    rig.node.destroy_publisher(pub)
    rig.reset()


def test_sim_node_imu_follows_rep_145(rig):
    from sensor_msgs.msg import Imu
    got: list = []
    rig.silence(1.0)                                      # standing still after the reset (settled)
    sub = rig.node.create_subscription(Imu, "imu", got.append, 50)
    rig.spin_until(lambda: len(got) >= 40, 10, "imu messages")
    rig.node.destroy_subscription(sub)
    msg = got[-1]
    assert msg.header.frame_id == "base_link"
    az = sorted(m.linear_acceleration.z for m in got[-30:])
    assert 8.8 < az[len(az) // 2] < 10.8, az              # standing: gravity, z up (median)
    for cov in (msg.orientation_covariance, msg.angular_velocity_covariance, msg.linear_acceleration_covariance):
        assert cov[0] > 0 and cov[4] > 0 and cov[8] > 0 and cov[1] == 0.0
    q = msg.orientation
    assert abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0) < 1e-6
