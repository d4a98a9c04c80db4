"""The bridges' joint_targets contract (pure): by name, subsets, unknown names, whole-message rejection, clamping."""
from __future__ import annotations

import array
import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from cpg_core.profile import load_robot_profile
from cpg_node_kit.joint_targets import UNKNOWN_NAMES_KEPT, JointTargetContract, TargetRejected, receive
from cpg_node_kit.rejections import RejectionLog
from support.log_lines import Lines

NAMES = ("a", "b", "c")


def contract() -> JointTargetContract:
    return JointTargetContract(NAMES, lower=[-100.0, -100.0, -1.0], upper=[100.0, 100.0, 1.0])


def test_merge_by_name_in_any_order_and_subsets_keep_the_rest():
    prev = np.array([1.0, 2.0, 0.5])
    up = contract().merge(prev, ["c", "a"], [0.25, 10.0])
    assert up.positions.tolist() == [10.0, 2.0, 0.25] and up.named == {"c": 0.25, "a": 10.0}
    assert up.unknown_names == () and up.clamped == 0
    assert prev.tolist() == [1.0, 2.0, 0.5]          # the caller's array is not modified


def test_unknown_names_are_ignored_reported_once_and_bounded():
    c = contract()
    up = c.merge(np.zeros(3), ["tail", "b"], [9.0, 5.0])       # a known name after an unknown one still counts
    assert up.positions.tolist() == [0.0, 5.0, 0.0] and up.unknown_names == ("tail",)
    assert up.new_unknown_names == ("tail",)
    assert c.merge(np.zeros(3), ["tail"], [1.0]).new_unknown_names == ()      # warned once
    for i in range(1000):
        c.merge(np.zeros(3), [f"x{i}"], [0.0])
    assert len(c.unknown.kept) == UNKNOWN_NAMES_KEPT and c.unknown.occurrences == 1002


def test_out_of_range_positions_are_clamped_and_counted():
    c = contract()
    up = c.merge(np.zeros(3), ["c", "a"], [3.0, -500.0])
    assert up.named == {"c": 1.0, "a": -100.0} and up.clamped == 2
    assert up.clamp_warning == ("joint_targets position of 'c' = 3.0 is outside its limits [-1, 1] rad: "
                                "clamped to 1")                  # the first clamped joint, value and range
    assert c.diagnostic_values()["clamped_joints_total"] == 2
    assert c.diagnostic_values()["clamped_joints_last"] == 2
    assert c.merge(np.zeros(3), ["c"], [0.5]).clamp_warning == ""
    assert c.diagnostic_values()["clamped_joints_last"] == 0


@pytest.mark.parametrize("positions", [array.array("d", [0.25, -0.5]), np.array([0.25, -0.5]), [1, 0]],
                         ids=["array.array (rclpy)", "numpy", "int"])
def test_in_range_positions_of_any_sequence_type_are_not_counted_as_clamped(positions):
    """rclpy hands JointState.position over as array.array; other containers give other number types."""
    c = contract()
    up = c.merge(np.zeros(3), ["c", "a"], positions)
    assert up.clamped == 0 and up.clamp_warning == "" and up.named == {"c": float(positions[0]),
                                                                      "a": float(positions[1])}


def test_counters_start_at_zero_and_count_accepted_messages():
    c = contract()
    assert c.diagnostic_values() == {"targets_accepted": 0, "unknown_joint_names": "",
                                     "unknown_joint_name_occurrences": 0, "clamped_joints_total": 0,
                                     "clamped_joints_last": 0}
    c.merge(np.zeros(3), ["a"], [1.0])
    c.merge(np.zeros(3), ["b"], [1.0])
    assert c.accepted == 2


def test_the_contract_of_a_profile_uses_its_joints_and_limits():
    profile = load_robot_profile("aibo_ers7")
    c = JointTargetContract.for_profile(profile)
    assert c.joint_names == profile.joint_names
    assert c.lower.tolist() == list(profile.lower) and c.upper.tolist() == list(profile.upper)
    name = profile.joint_names[0]
    assert c.merge(np.zeros(len(profile.joint_names)), [name], [1e3]).named[name] == profile.upper[0]


def test_an_update_is_immutable():
    up = contract().merge(np.zeros(3), ["a"], [1.0])
    with pytest.raises(dataclasses.FrozenInstanceError):
        up.clamped = 5   # type: ignore[misc]


def test_the_unknown_name_cap_is_the_documented_sixteen():
    assert UNKNOWN_NAMES_KEPT == 16      # README "The joint_targets contract" and /diagnostics promise it


def _logs() -> tuple[RejectionLog, RejectionLog, Lines, Lines]:
    rejected, warned = Lines(), Lines()
    return RejectionLog(rejected, 1.0), RejectionLog(warned, 1.0, prefix=""), rejected, warned


def test_receive_logs_a_rejection_as_an_error_and_returns_none():
    rejections, warnings, rejected, warned = _logs()
    msg = SimpleNamespace(name=["a", "b"], position=[1.0], velocity=[], effort=[])
    assert receive(contract(), np.zeros(3), msg, rejections, warnings) is None
    assert rejected.lines == [("error", "rejected joint_targets: joint_targets has 2 names but 1 positions: "
                                        "expected exactly one position per name; keeping the previous targets")]
    assert warned.lines == [] and rejections.counts == {"length": 1}


def test_receive_warns_once_per_new_unknown_name_and_about_a_clamp():
    rejections, warnings, rejected, warned = _logs()
    c = contract()
    msg = SimpleNamespace(name=["x", "c", "y"], position=[0.0, 5.0, 0.0], velocity=[], effort=[])
    up = receive(c, np.zeros(3), msg, rejections, warnings)
    assert up is not None and up.named == {"c": 1.0}
    assert [level for level, _ in warned.lines] == ["warning"] * 3
    texts = [t for _, t in warned.lines]
    assert "unknown joint 'x'" in texts[0] and "unknown joint 'y'" in texts[1] and "clamped to 1" in texts[2]
    assert rejected.lines == [] and warnings.counts == {"unknown_name": 2, "clamped": 1}
    receive(c, np.zeros(3), SimpleNamespace(name=["x"], position=[0.0], velocity=[], effort=[]),
            rejections, warnings)
    assert warnings.counts == {"unknown_name": 2, "clamped": 1}     # 'x' is not new: no second warning


@pytest.mark.parametrize("names, positions, velocities, kind, text", [
    (["a", "b"], [1.0], [], "length", "2 names but 1 positions"),
    (["a"], [1.0, 2.0], [], "length", "1 names but 2 positions"),
    (["a", "b"], [1.0, 2.0], [0.0], "length", "2 names but 1 velocities"),
    (["a", "b"], [1.0, math.nan], [], "non_finite", "position of 'b' = nan"),
    (["a"], [math.inf], [], "non_finite", "'a' = inf"),
    (["a"], [0.0], [math.nan], "non_finite", "velocity of 'a' = nan"),
    (["tail"], [-math.inf], [], "non_finite", "'tail' = -inf"),      # even on a name we would ignore
    (["a", "a"], [1.0, 2.0], [], "duplicate", "'a' twice"),
    ([], [], [], "empty", "no names"),
])
def test_bad_messages_are_rejected_whole_with_a_reason(names, positions, velocities, kind, text):
    c = contract()
    with pytest.raises(TargetRejected) as err:
        c.merge(np.zeros(3), names, positions, velocities)
    assert err.value.kind == kind and text in err.value.reason
    assert c.accepted == 0


def test_a_huge_name_is_quoted_short():
    with pytest.raises(TargetRejected) as err:
        contract().merge(np.zeros(3), ["x" * 1_000_000, "x" * 1_000_000], [0.0, 0.0])
    assert len(err.value.reason) < 300
