"""The demo puts a fallen simulated robot back on its feet before the next command (the runner's fall rule)."""
from __future__ import annotations

import math

from demo_recorder import PICK_UP_COMMAND, Recorder, Recording


class FakeCli:   # stands in for the ros2 command runner only; the rule under test is Recorder.robot_down
    def __init__(self) -> None:
        self.lines: list[str] = []

    def run(self, line: str):
        self.lines.append(line)
        return type("Result", (), {"ok": True, "text": ""})()


def recorder_with(xyz: list[float], roll_rad: float) -> Recorder:
    rec = Recorder.__new__(Recorder)
    rec.bridge, rec.cli = "sim", FakeCli()
    rec.rec = Recording(odom_t=[0.0, 1.0], odom_xyz=[[0.0, 0.0, 0.12], xyz], target_t=[5.0],
                        odom_quat=[[0.0, 0.0, 0.0, 1.0], [math.sin(roll_rad / 2), 0.0, 0.0, math.cos(roll_rad / 2)]])
    return rec


def test_a_robot_on_its_side_is_down_and_is_picked_up_with_the_reset_service():
    standing = recorder_with([0.3, 0.0, 0.118], 0.1)
    assert standing.robot_down() is None
    lying = recorder_with([0.3, 0.0, 0.05], 1.4)
    why = lying.robot_down()
    assert why is not None and "roll +80 deg" in why and "0.050 m" in why
    lying.pick_up()
    assert lying.cli.lines == [PICK_UP_COMMAND] and lying.rec.resets == [5.0]
    low = recorder_with([0.3, 0.0, 0.05], 0.0)   # flat but sunk below half the standing height
    assert low.robot_down() is not None
