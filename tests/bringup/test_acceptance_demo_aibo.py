"""Acceptance (issue 6): the same demo with the hardware bridge (`make demo-aibo`, shortened in time).

aibo_node against mock_urbi_server behind the SAME cpg_node line and the SAME plan commands as the sim demo
(both compared with config/demo_plan.yaml): the swap changes only the bridge processes.
"""
import pytest

from demo_acceptance_common import check_drives_like_a_user, check_report, run_demo, table_rows

pytestmark = [pytest.mark.ros, pytest.mark.timeout(300)]


def test_demo_with_aibo_node_and_the_mock_robot_uses_the_same_cpg_commands(tmp_path):
    stdout = run_demo("aibo", tmp_path)
    check_drives_like_a_user(stdout)
    assert "  ros2 run aibo_bridge mock_urbi_server --port 0\n" in stdout
    assert "  ros2 run aibo_bridge aibo_node --ros-args -p port:=" in stdout
    assert "ros2 run sim_bridge sim_node" not in stdout
    rows = table_rows(stdout)
    assert {r[1] for r in rows} >= {"walk", "trot", "pace", "bound"}, rows
    check_report(tmp_path, ("joints.png",), ("aibo_node", "mock_urbi_server", "cpg_node"))
