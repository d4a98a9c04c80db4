"""Acceptance (issue 6): the demo with the simulated robot, as `make demo` runs it (shortened in time).

cpg_node + sim_node as separate processes, driven with the plan's ros2 commands (walk -> trot -> pace -> bound
-> walk, a frequency and an amplitude change, a stop service call); progress lines, the per-gait table (speed,
drift, duty factors, footfall lags, falls) and a report folder with the four plots linked from summary.md.
"""
import pytest

from demo_acceptance_common import SIM_CLOCK, check_drives_like_a_user, check_report, run_demo, table_rows

pytestmark = [pytest.mark.ros, pytest.mark.sim, pytest.mark.timeout(300)]


def test_demo_with_sim_node_drives_every_gait_and_writes_the_report(tmp_path):
    stdout = run_demo("sim", tmp_path)
    check_drives_like_a_user(stdout, clock=SIM_CLOCK)
    assert "  ros2 run sim_bridge sim_node --ros-args -p sim_time:=true\n" in stdout
    header = next(l for l in stdout.splitlines() if l.startswith("| segment"))
    for column in ("speed m/s", "lateral drift m", "heading drift deg", "duty LF/RF/RH/LH", "lags", "fell"):
        assert column in header, header
    rows = table_rows(stdout)
    assert {r[1] for r in rows} >= {"walk", "trot", "pace", "bound"}, rows
    for r in rows:
        float(r[2])                                              # a measured speed in every row
        assert r[-1] in ("yes", "no")
    check_report(tmp_path, ("gait_diagram.png", "joints.png", "body_path.png", "speed.png", "cmd_vel_path.png",
                            "cmd_vel_speed_yaw.png"),
                 ("sim_node", "cpg_node"))
