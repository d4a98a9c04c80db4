"""The bridges' joint_targets contract (pure): by name, subsets, unknown names, whole-message rejection, clamping."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cpg_node_kit.joint_targets import UNKNOWN_NAMES_KEPT, JointTargetContract, TargetRejected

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
    up = c.merge(np.zeros(3), ["b", "tail"], [5.0, 9.0])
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
    assert c.diagnostic_values()["clamped_joints_total"] == 2


@pytest.mark.parametrize("names, positions, velocities, kind, text", [
    (["a", "b"], [1.0], [], "length", "2 names but 1 positions"),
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
