"""Gait transitions by switching the phase-difference matrix online, along a moving set point.

Why not just swap the matrix: for two patterns that differ by half a cycle on some legs (trot <-> pace <-> bound,
bound -> walk) the old pattern is an equilibrium of the new network, and an unstable one (a saddle). A network
sitting exactly on the old gait never leaves it; one that is 1e-9 rad off needs about 1.6 s.

What is done instead: the target pattern (the phase of every oscillator relative to oscillator 0) is moved
continuously from where the network IS to the new gait, over ``duration_s`` with a smooth profile s(t) in
[0, 1]. The pattern is written as tree coordinates (each oscillator's phase relative to a parent: the body
oscillators relative to oscillator 0, each leg oscillator relative to its leg's J1) and every coordinate moves
along its shortest way round the circle. A coordinate that must move by (nearly) half a cycle, a tie, moves
forward (+pi), the same way for all of them: that is the deliberate symmetry breaking. For trot <-> pace the
halfway pattern is then a four-beat walk (the paper routes its examples through the walk as well).
At every instant the dphi matrix is the one of a consistent pattern, whose lock is a stable equilibrium (the
linearisation is -lambda times the Laplacian of the coupling graph), so the network tracks a moving, stable set
point and can never be left on a saddle. Phases and outputs stay continuous because only parameters change,
and the caller can blend anything else (the joint mapping, the frequency) with the same s(t).

Feed-forward: while the set point moves, each oscillator's frequency is offset by the set point's own rate,
w_i + dpsi_i/dt - mean_k(dpsi_k/dt) (the mean is removed so the shift is shared out and the gait's mean rhythm is
kept). A network on the pattern then follows the moving set point exactly instead of lagging behind it, so a
switch completes when the set point arrives, whatever the coupling structure (the two-way leg chains of the AIBO
network make the purely coupling-driven tracking several times slower). The coupling corrects what is left
(discretisation, perturbations, a start off the pattern). With a smooth profile, ds/dt starts and ends at 0,
so the frequencies, like the phases, change continuously.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from .errors import CpgConfigError
from .network import OscillatorNetwork, pattern_error, pattern_offsets, wrap_pi

TWO_PI = 2.0 * math.pi


def _linear(x: float) -> tuple[float, float]:
    return x, 1.0


def _smoothstep(x: float) -> tuple[float, float]:
    return x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x)


def _cosine(x: float) -> tuple[float, float]:
    return 0.5 - 0.5 * math.cos(math.pi * x), 0.5 * math.pi * math.sin(math.pi * x)


# profile(x) -> (s, ds/dx) for x in [0, 1]
PROFILES: dict[str, Callable[[float], tuple[float, float]]] = {
    "linear": _linear, "smoothstep": _smoothstep, "cosine": _cosine}


@dataclass(frozen=True)
class TransitionSettings:
    duration_s: float = 0.2          # time the set point takes from the old to the new pattern
    profile: str = "smoothstep"      # shape of s(t), one of PROFILES
    tolerance_rad: float = 0.05      # a transition is complete when the pattern error is below this
    tie_tolerance_rad: float = 0.1   # coordinate moves within this of half a cycle count as ties (go forward)
    feed_forward: bool = True        # offset the frequencies by the set point's rate while it moves

    @staticmethod
    def from_dict(data: Mapping[str, Any] | None) -> "TransitionSettings":
        data = dict(data or {})
        keys = ("duration_s", "profile", "tolerance_rad", "tie_tolerance_rad", "feed_forward")
        unknown = set(data) - set(keys)
        if unknown:
            raise CpgConfigError("transition", sorted(unknown), f"only the keys {list(keys)}")
        out = TransitionSettings(**data)
        out.validate()
        return out

    def validate(self) -> None:
        for name in ("duration_s", "tolerance_rad", "tie_tolerance_rad"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise CpgConfigError(f"transition.{name}", v, "a finite number >= 0")
        if self.tie_tolerance_rad >= math.pi / 2:
            raise CpgConfigError("transition.tie_tolerance_rad", self.tie_tolerance_rad, "a number < pi/2")
        if not isinstance(self.feed_forward, bool):
            raise CpgConfigError("transition.feed_forward", self.feed_forward, "true or false")
        if self.profile not in PROFILES:
            raise CpgConfigError("transition.profile", self.profile, f"one of {sorted(PROFILES)}")


class PatternTree:
    """Tree coordinates of a phase pattern: q_k = psi_k - psi_parent(k); the root (parent = itself) has psi = 0."""

    def __init__(self, parents: Sequence[int] | np.ndarray) -> None:
        parents = [int(p) for p in parents]
        n = len(parents)
        roots = [k for k, p in enumerate(parents) if p == k]
        if len(roots) != 1 or any(not 0 <= p < n for p in parents):
            raise CpgConfigError("pattern parents", parents, "indices in range with exactly one root (parent = self)")
        order: list[int] = [roots[0]]
        placed = {roots[0]}
        while len(order) < n:
            added = [k for k in range(n) if k not in placed and parents[k] in placed]
            if not added:
                raise CpgConfigError("pattern parents", parents, "a tree (no cycles)")
            order += added
            placed.update(added)
        self.parents = np.array(parents)
        self.root = roots[0]
        self._order = [k for k in order if k != self.root]

    def coordinates(self, phases: np.ndarray) -> np.ndarray:
        return wrap_pi(np.asarray(phases) - np.asarray(phases)[self.parents])

    def phases(self, q: np.ndarray) -> np.ndarray:
        psi = np.zeros(len(q))
        for k in self._order:
            psi[k] = psi[self.parents[k]] + q[k]
        return psi


class PatternTransition:
    """The moving set point from ``start`` to ``target`` (patterns, rad), as a function of elapsed time."""

    def __init__(self, tree: PatternTree, start: np.ndarray, target: np.ndarray, settings: TransitionSettings):
        self.tree = tree
        self.settings = settings
        self._profile = PROFILES[settings.profile]
        q0 = tree.coordinates(start)
        dq = wrap_pi(tree.coordinates(target) - q0)
        dq = np.where(dq < -math.pi + settings.tie_tolerance_rad, dq + TWO_PI, dq)  # ties go forward
        self._q0, self._dq = q0, dq
        shift = tree.phases(dq)                      # total travel of each oscillator's set point
        self.shift = shift - shift.mean()            # shared out: the mean rhythm is kept
        self.target = np.asarray(target, dtype=float).copy()

    def at(self, elapsed: float) -> tuple[np.ndarray, float, float]:
        """(pattern, s, ds/dt) after ``elapsed`` seconds."""
        T = self.settings.duration_s
        if T <= 0.0 or elapsed >= T:
            return self.target, 1.0, 0.0
        s, ds = self._profile(max(elapsed, 0.0) / T)
        return self.tree.phases(self._q0 + s * self._dq), s, ds / T


class PatternScheduler:
    """Owns the set-point pattern of a network and drives its dphi matrix through transitions."""

    def __init__(self, network: OscillatorNetwork, parents: Sequence[int] | np.ndarray, pattern: Any,
                 settings: TransitionSettings = TransitionSettings(), body: Sequence[int] | np.ndarray | None = None) -> None:
        settings.validate()
        self.network = network
        self.tree = PatternTree(parents)
        self.settings = settings
        self.body = np.arange(network.n) if body is None else np.asarray(body)
        self.pattern = self._check_pattern(pattern)
        self.target = self.pattern.copy()
        self.transition: PatternTransition | None = None
        self.elapsed = 0.0
        self.blend = 1.0          # s(t) of the current transition (1 when none)
        self.blend_rate = 0.0     # ds/dt
        self.base_omega = network.omega.copy()
        self.network.set_coupling(phase_offsets=pattern_offsets(self.pattern))

    def set_base_omega(self, omega: Any) -> None:
        """Set the frequencies without feed-forward (a float or (N,) array the caller validated); applies at once."""
        self.base_omega[:] = omega
        if self.transition is not None and self.settings.feed_forward:
            self.network.set_omega_unchecked(self.base_omega + self.transition.shift * self.blend_rate)
        else:
            self.network.set_omega_unchecked(self.base_omega)

    def _check_pattern(self, pattern: Any) -> np.ndarray:
        p = np.array(pattern, dtype=float)
        if p.shape != (self.network.n,) or not np.all(np.isfinite(p)):
            raise CpgConfigError("pattern", pattern, f"{self.network.n} finite phases (rad)")
        return p

    def switch(self, target: Any, start: Any = None) -> None:
        """Start moving the set point to ``target``; ``start`` defaults to the network's measured pattern."""
        target = self._check_pattern(target)
        if start is None:
            theta = self.network.theta
            start = theta if theta.ndim == 1 else self.pattern
        self.transition = PatternTransition(self.tree, np.asarray(start, dtype=float), target, self.settings)
        self.target = target
        self.elapsed = 0.0
        self._apply(*self.transition.at(0.0))

    def _apply(self, pattern: np.ndarray, s: float, ds: float) -> None:
        self.pattern = pattern
        self.blend, self.blend_rate = s, ds
        self.network.set_phase_offsets_unchecked(pattern_offsets(pattern))
        if self.settings.feed_forward and self.transition is not None:
            self.network.set_omega_unchecked(self.base_omega + self.transition.shift * ds)

    def move_set_point(self, pattern: Any) -> None:
        """Replace the set point at once, outside a transition (a small move, e.g. a lead following the command).

        Phases are states, so the outputs stay continuous; the coupling pulls the network to the new pattern.
        """
        if self.transition is not None:
            raise CpgConfigError("move_set_point", "during a transition", "a call once the set point has arrived")
        self.pattern = self.target = self._check_pattern(pattern)
        self.network.set_phase_offsets_unchecked(pattern_offsets(self.pattern))

    @property
    def moving(self) -> bool:
        """True while the set point is still on its way."""
        return self.transition is not None

    def advance(self, dt: float) -> None:
        """Move the set point by dt (call before stepping the network over dt)."""
        if self.transition is None:
            return
        self.elapsed += dt
        self._apply(*self.transition.at(self.elapsed))
        if self.elapsed >= self.settings.duration_s:
            self.transition = None
            self.network.set_omega_unchecked(self.base_omega)

    def error(self, indices: Sequence[int] | None = None) -> Any:
        """Worst pairwise phase error of the given oscillators (default: body) to the TARGET pattern."""
        idx = self.body if indices is None else np.asarray(indices)
        theta = self.network.theta
        return pattern_error(theta[..., idx], self.target[idx])

    def in_progress(self) -> bool:
        err = self.error()
        return self.moving or bool(np.max(err) >= self.settings.tolerance_rad)
