"""Joint targets received by name: validate one JointState's names/positions and merge them into a target vector.

Pure Python + numpy (no rclpy), so the rules are easy to test: a message either updates the targets of the joints it
names, or is rejected as a whole with a reason and leaves every target as it was.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cpg_core.errors import quote


class TargetRejected(ValueError):
    """A joint_targets message was refused; `reason` names the offending value and what is allowed."""

    def __init__(self, kind: str, reason: str) -> None:
        self.kind = kind      # short key for counting and log throttling: length, non_finite, duplicate, empty
        self.reason = reason
        super().__init__(reason)


@dataclass(frozen=True)
class TargetUpdate:
    """The outcome of one accepted message: the new full target vector and the names we do not know."""
    positions: np.ndarray           # (n_joints,) rad, profile order; joints not named keep their previous target
    updated: int                    # how many known joints the message set
    unknown_names: tuple[str, ...]  # names not in the profile (ignored)


class TargetMerger:
    """Maps JointState names to profile indices and merges positions into the previous targets."""

    def __init__(self, joint_names: Sequence[str]) -> None:
        self.joint_names = tuple(joint_names)
        self._index = {name: i for i, name in enumerate(self.joint_names)}

    def merge(self, previous: np.ndarray, names: Sequence[str], positions: Sequence[float]) -> TargetUpdate:
        """Return the targets after applying (names, positions) to `previous`, or raise TargetRejected.

        `previous` is not modified. Unknown names are ignored (reported in the result); a message naming no
        known joint is accepted but changes nothing.
        """
        if len(names) == 0:
            raise TargetRejected("empty", "joint_targets has no names: expected one name per position, "
                                          f"from {list(self.joint_names)}")
        if len(positions) != len(names):
            raise TargetRejected("length", f"joint_targets has {len(names)} names but {len(positions)} positions: "
                                           "expected exactly one position per name")
        seen: set[str] = set()
        for name, value in zip(names, positions):
            if name in seen:
                raise TargetRejected("duplicate", f"joint_targets names {quote(name)} twice: expected each joint once")
            seen.add(name)
            if not math.isfinite(value):
                raise TargetRejected("non_finite", f"joint_targets position of {quote(name)} = {value!r}: "
                                                   "expected a finite angle in rad")
        merged = np.array(previous, dtype=float, copy=True)
        unknown: list[str] = []
        updated = 0
        for name, value in zip(names, positions):
            i = self._index.get(name)
            if i is None:
                unknown.append(name)
            else:
                merged[i] = value
                updated += 1
        return TargetUpdate(positions=merged, updated=updated, unknown_names=tuple(unknown))
