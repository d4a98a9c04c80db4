"""`gait: auto` on the simulated robot (sans-ROS runner, closed loop on the simulated yaw): a speed the walk
cannot make switches it to trot through the CPG's transition, and the robot then goes that speed, straight."""
import numpy as np
import pytest

from sim_bridge.drive import Drive
from sim_bridge.runner import run_gait

pytestmark = pytest.mark.sim

SWITCH_S = 6.0


def test_a_speed_beyond_the_walk_switches_to_trot_and_is_reached_without_losing_the_heading():
    # sim_feet: the walk makes at most 0.28 m/s (config/speed_map_sim_feet.yaml), the trot 0.40
    drive = Drive(lambda t: (0.10 if t < SWITCH_S else 0.35, 0.0), closed_loop=True, auto_gait=True)
    m = run_gait("walk", 16.0, drive=drive, record_series=True, warmup_s=0.0, friction=0.9)
    assert not m.fell
    d, s = m.series["drive"], m.series
    gait = np.asarray(d["gait"])
    assert set(gait[d["t"] < SWITCH_S]) == {"walk"} and set(gait[d["t"] >= SWITCH_S + 0.1]) == {"trot"}
    judged = s["t"] >= SWITCH_S + 5.0                 # the transition and the speed ramp are over
    xy, t = s["xyz"][judged, :2], s["t"][judged]
    speed = np.linalg.norm(xy[-1] - xy[0]) / (t[-1] - t[0])
    assert speed == pytest.approx(0.35, rel=0.15)      # the walk alone tops out at 0.28 m/s
    yaw = np.unwrap(s["yaw"])
    before = np.mean(yaw[(s["t"] > SWITCH_S - 2.0) & (s["t"] < SWITCH_S)])
    assert abs(np.degrees(np.mean(yaw[judged]) - before)) < 10.0   # issue 10: a gait switch turns < 10 deg
