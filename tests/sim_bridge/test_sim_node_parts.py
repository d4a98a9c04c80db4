"""sim_node's pure parts: step pacing, REP 105 twist frame, parameter defaults, launch file."""
from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from cpg_core.config import load_yaml
from sim_bridge.ros_messages import quaternion_to_matrix, world_twist_to_body
from sim_bridge.ros_pacing import StepPacer

def test_pacer_runs_steps_as_wall_time_passes():
    p = StepPacer(dt=0.001, real_time_factor=1.0, max_lag_s=0.05)
    p.start(100.0)
    assert p.steps_due(100.0, 0) == 0 and p.wait_s(100.0, 0) == pytest.approx(0.001)
    assert p.steps_due(100.0035, 0) == 3          # steps 1..3 are due by 3.5 ms
    assert p.steps_due(100.0035, 3) == 0
    assert p.wait_s(100.0035, 3) == pytest.approx(0.0005)


def test_pacer_eager_runs_the_next_step_at_most_one_step_early():
    p = StepPacer(dt=0.001, real_time_factor=1.0, max_lag_s=0.05)
    p.start(0.0)
    assert p.steps_due(0.0004, 0, eager=True) == 1          # step 1 (due at 1 ms) runs now for fresh targets
    assert p.steps_due(0.0004, 1, eager=True) == 0          # step 2 is 1.6 ms away: more than one step early
    assert p.wait_s(0.0004, 1, eager=True) == pytest.approx(0.0006)
    assert p.steps_due(0.0021, 1) == 1                       # the schedule itself did not move


def test_pacer_real_time_factor_scales_the_wall_period():
    p = StepPacer(dt=0.001, real_time_factor=4.0, max_lag_s=0.05)
    p.start(0.0)
    assert p.steps_due(0.001, 0) == 4


def test_pacer_drops_a_backlog_after_a_stall_and_counts_it():
    p = StepPacer(dt=0.001, real_time_factor=1.0, max_lag_s=0.05)
    p.start(0.0)
    assert p.steps_due(1.0, 0) == 1 and p.lag_resets == 1 and p.dropped_s > 0.9
    assert p.steps_due(1.0, 1) == 0                # back on schedule from now on
    assert p.steps_due(1.0021, 1) == 2


def test_pacer_unpaced_runs_batches():
    p = StepPacer(dt=0.001, real_time_factor=0.0, max_lag_s=0.05, batch_steps=5)
    p.start(0.0)
    assert p.steps_due(0.0, 0) == 5 and p.wait_s(0.0, 0) == 0.0


@pytest.mark.parametrize("bad", [dict(dt=0.0), dict(real_time_factor=-1.0), dict(max_lag_s=math.nan)])
def test_pacer_rejects_bad_settings(bad):
    kwargs = dict(dt=0.001, real_time_factor=1.0, max_lag_s=0.05) | bad
    with pytest.raises(ValueError, match=next(iter(bad))):
        StepPacer(**kwargs)


def test_odom_twist_is_expressed_in_the_body_frame():
    yaw = math.pi / 2                                  # body x points along world y
    q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    v_body, w_body = world_twist_to_body(q, (0.0, 1.0, 0.0), (0.0, 0.0, 0.5))
    np.testing.assert_allclose(v_body, [1.0, 0.0, 0.0], atol=1e-12)   # moving forward
    np.testing.assert_allclose(w_body, [0.0, 0.0, 0.5], atol=1e-12)
    r = quaternion_to_matrix((0.1, -0.2, 0.3, 0.9))
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)


def test_every_default_is_documented_and_typed():
    from cpg_node_kit.parameters import load_defaults
    defaults, descriptions = load_defaults("sim_node.yaml", "sim_node")
    assert all(descriptions.get(name) for name in defaults), "every parameter is described in the file"
    assert defaults["sim_time"] is False and defaults["gui"] is False     # real time, headless by default
    assert isinstance(defaults["state_rate_hz"], float)


def test_launch_file_declares_its_arguments_and_reads_defaults_from_config(repo_root: Path):
    path = repo_root / "src" / "sim_bridge" / "launch" / "sim.launch.py"
    tree = ast.parse(path.read_text())
    declared = {node.args[0].value for node in ast.walk(tree)
                if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "DeclareLaunchArgument"}
    assert declared == {"gui", "sim_time", "real_time_factor", "with_cpg", "gait", "mapping"}
    assert any(isinstance(n, ast.FunctionDef) and n.name == "generate_launch_description" for n in tree.body)
    # The keys the launch file reads exist.
    assert "gait" in load_yaml("cpg_node.yaml")["/**"]["ros__parameters"]
    assert load_yaml("sim_physics.yaml")["runner"]["mapping"]
    assert "sim_time" in load_yaml("sim_node.yaml")["/**"]["ros__parameters"]


def _status(rtf: float | None, behind_below: float | None):
    from cpg_node_kit.joint_targets import JointTargetContract
    from cpg_node_kit.rejections import RejectionLog
    from cpg_core.profile import load_robot_profile
    from sim_bridge.ros_diagnostics import SimCounters, sim_status

    class _Log:
        def warning(self, *_a, **_k): ...
        info = error = warning
    profile = load_robot_profile()
    contract = JointTargetContract(profile.joint_names, profile.lower, profile.upper)
    return sim_status("sim", "pybullet", SimCounters(targets_received=5), contract, RejectionLog(_Log(), 1.0),
                      stale=False, since_target_s=0.01, sim_time_s=10.0, dt=0.001, rtf_target=1.0,
                      rtf_measured=1.0, lag_resets=3, receive_to_apply={}, stamp_to_apply={},
                      behind_below=behind_below, rtf_sustained=rtf)


def test_a_simulation_behind_the_wall_clock_warns_and_says_what_to_do():
    slow = _status(0.6, 0.9)
    assert slow.level == slow.WARN
    assert "real_time_factor 0.60" in slow.message and "sim_time:=true" in slow.message, slow.message
    assert _status(0.95, 0.9).level == slow.OK
    assert _status(0.6, None).level == slow.OK          # on simulated time a slow simulation is only slower
    assert _status(None, 0.9).level == slow.OK          # not yet a whole window measured
