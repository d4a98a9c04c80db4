"""cmd_vel with linear.x = 0 in trot turns the robot almost in place (sans-ROS runner, closed loop on the
simulated yaw): README "Steering with cmd_vel", turning on the spot."""
import numpy as np
import pytest

from sim_bridge.drive import Drive
from sim_bridge.runner import run_gait

pytestmark = pytest.mark.sim


@pytest.mark.parametrize("yaw_rate", [0.3, -0.3])
def test_trot_turns_on_the_spot_the_commanded_way(yaw_rate):
    m = run_gait("trot", 8.0, drive=Drive(lambda t: (0.0, yaw_rate), closed_loop=True), warmup_s=3.0,
                 record_series=True)
    s = m.series
    judged = s["t"] >= 3.0
    yaw, xy = np.unwrap(s["yaw"][judged]), s["xyz"][judged, :2]
    rate = (yaw[-1] - yaw[0]) / (s["t"][judged][-1] - s["t"][judged][0])
    assert not m.fell
    assert np.sign(rate) == np.sign(yaw_rate) and abs(rate) > 0.1, rate   # turns, the commanded way
    # ... in place: the trunk stays within a trunk length or so of where the turn was judged from
    assert np.max(np.hypot(*(xy - xy[0]).T)) < 0.45
