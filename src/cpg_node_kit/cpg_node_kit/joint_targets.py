"""The joint_targets contract of both bridges (pure: no rclpy), so swapping sim_node for aibo_node changes
nothing a publisher can observe.

A sensor_msgs/JointState on joint_targets is matched BY NAME against the robot profile:
- rejected as a whole, with a reason naming the value and what is allowed, and every target kept: no names;
  positions (or a non-empty velocity / effort) not one per name; a name twice; a NaN/inf position or velocity;
- accepted: the named joints get their positions, clamped to the profile's joint limits (counted, and warned
  about with the value and the range); joints not named keep their targets; names the profile does not have
  are ignored and warned about once (the first `UNKNOWN_NAMES_KEPT` remembered for /diagnostics, every
  occurrence counted).
The bridges log the warnings through a RejectionLog of their own (throttled; not counted as rejections).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

import numpy as np

from cpg_core.errors import quote

UNKNOWN_NAMES_KEPT = 16    # distinct unknown joint names remembered (and shown); hostile input cannot grow more


class TargetRejected(ValueError):
    """A joint_targets message was refused; `reason` names the offending value and what is allowed."""

    def __init__(self, kind: str, reason: str) -> None:
        self.kind = kind      # counted and throttled by: empty, length, duplicate, non_finite
        self.reason = reason
        super().__init__(reason)


@dataclass(frozen=True)
class TargetUpdate:
    """One accepted message: the full target vector after it, and what it named."""
    positions: np.ndarray               # (n_joints,) rad, profile order, within the limits
    named: dict[str, float]             # known joints this message set (clamped), rad
    unknown_names: tuple[str, ...]      # names not in the profile (ignored)
    new_unknown_names: tuple[str, ...]  # of those, the ones remembered for the first time (warn about these)
    clamped: int                        # positions clamped to the joint limits
    clamp_warning: str = ""             # the first clamped joint, its value and range ("" if none)


@dataclass
class UnknownNames:
    kept: set[str] = field(default_factory=set)
    occurrences: int = 0

    def note(self, name: str) -> bool:
        """Count one unknown name; True if it is new and remembered (the first UNKNOWN_NAMES_KEPT only)."""
        self.occurrences += 1
        if name in self.kept or len(self.kept) >= UNKNOWN_NAMES_KEPT:
            return False
        self.kept.add(name)
        return True

    def text(self) -> str:
        """The remembered names, each quoted short (a 1 MB name shows as a prefix)."""
        return ", ".join(quote(n) for n in sorted(self.kept))


class JointTargetContract:
    """Validates joint_targets messages and merges them into the bridge's target vector; counts what it saw."""

    def __init__(self, joint_names: Sequence[str], lower: Sequence[float], upper: Sequence[float]) -> None:
        self.joint_names = tuple(joint_names)
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self._index = {name: i for i, name in enumerate(self.joint_names)}
        self.unknown = UnknownNames()
        self.accepted = 0
        self.clamped_total = 0
        self.clamped_last = 0

    @classmethod
    def for_profile(cls, profile) -> "JointTargetContract":
        return cls(profile.joint_names, profile.lower, profile.upper)

    def merge(self, previous: np.ndarray, names: Sequence[str], positions: Sequence[float],
              velocities: Sequence[float] = (), efforts: Sequence[float] = ()) -> TargetUpdate:
        """The targets after applying one message to `previous` (not modified), or raise TargetRejected."""
        n = len(names)
        if n == 0:
            raise TargetRejected("empty", "joint_targets has no names: expected one name per position, "
                                          f"from {list(self.joint_names)}")
        if len(positions) != n:
            raise TargetRejected("length", f"joint_targets has {n} names but {len(positions)} positions: "
                                           "expected exactly one position per name")
        for field_name, values in (("velocities", velocities), ("efforts", efforts)):
            if len(values) not in (0, n):
                raise TargetRejected("length", f"joint_targets has {n} names but {len(values)} {field_name}: "
                                               "expected none or one per name")
        seen: set[str] = set()
        for i, name in enumerate(names):
            if name in seen:
                raise TargetRejected("duplicate", f"joint_targets names {quote(name)} twice: expected each joint once")
            seen.add(name)
            for what, unit, values in (("position", "rad", positions), ("velocity", "rad/s", velocities)):
                if len(values) and not math.isfinite(values[i]):   # len: numpy arrays have no truth value
                    raise TargetRejected("non_finite", f"joint_targets {what} of {quote(name)} = {values[i]!r}: "
                                                       f"expected a finite number ({unit})")
        merged = np.array(previous, dtype=float, copy=True)
        named: dict[str, float] = {}
        unknown: list[str] = []
        new_unknown: list[str] = []
        clamped, warning = 0, ""
        for name, value in zip(names, positions):
            index = self._index.get(name)
            if index is None:
                unknown.append(name)
                if self.unknown.note(name):
                    new_unknown.append(name)
                continue
            q = min(max(float(value), self.lower[index]), self.upper[index])
            if q != value:
                clamped += 1
                warning = warning or (f"joint_targets position of {quote(name)} = {value!r} is outside its limits "
                                      f"[{self.lower[index]:.4g}, {self.upper[index]:.4g}] rad: clamped to {q:.4g}")
            merged[index] = named[name] = q
        self.accepted += 1
        self.clamped_last = clamped
        self.clamped_total += clamped
        return TargetUpdate(merged, named, tuple(unknown), tuple(new_unknown), clamped, warning)

    def diagnostic_values(self) -> dict[str, object]:
        """The keys both bridges' /diagnostics carry about joint_targets (with RejectionLog's rejected_*)."""
        return {"targets_accepted": self.accepted,
                "unknown_joint_names": self.unknown.text(),
                "unknown_joint_name_occurrences": self.unknown.occurrences,
                "clamped_joints_total": self.clamped_total,
                "clamped_joints_last": self.clamped_last}

    def unknown_name_warning(self, name: str) -> str:
        return (f"joint_targets names unknown joint {quote(name)}: ignored (known: {', '.join(self.joint_names)}; "
                f"the first {UNKNOWN_NAMES_KEPT} unknown names are shown on /diagnostics)")


def receive(contract: JointTargetContract, previous: np.ndarray, msg: Any, rejections: Any,
            warnings: Any) -> Optional[TargetUpdate]:
    """One JointState through the contract, logged as both bridges log it: a rejection with its reason on
    `rejections`, each new unknown name and a clamp on `warnings` (RejectionLogs). None if rejected."""
    try:
        update = contract.merge(previous, msg.name, msg.position, msg.velocity, msg.effort)
    except TargetRejected as exc:
        rejections.reject(exc.kind, exc.reason, what="joint_targets", consequence="keeping the previous targets")
        return None
    for name in update.new_unknown_names:
        warnings.reject("unknown_name", contract.unknown_name_warning(name), what="joint name", warning=True)
    if update.clamp_warning:
        warnings.reject("clamped", update.clamp_warning, what="joint_targets", warning=True)
    return update
