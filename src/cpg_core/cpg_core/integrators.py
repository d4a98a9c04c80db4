"""Fixed-step explicit Runge-Kutta integration; the method is data (a Butcher tableau), as in scipy's RK tables.

`RungeKuttaStepper` owns the stage scratch for one state shape and advances ``y`` in place by ``h`` with any
tableau from `METHODS`. The derivative function has the signature ``f(y, out)`` and must write dy/dt into
``out`` (same shape as ``y``) without allocating; the stepper checks nothing per step.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .errors import CpgConfigError

Derivative = Callable[[np.ndarray, np.ndarray], None]


@dataclass(frozen=True)
class ButcherTableau:
    """An explicit Runge-Kutta method: ``a`` strictly lower triangular, weights ``b``, nodes ``c``."""
    name: str
    order: int
    a: tuple[tuple[float, ...], ...]
    b: tuple[float, ...]
    c: tuple[float, ...]

    @property
    def stages(self) -> int:
        return len(self.b)


EULER = ButcherTableau("euler", 1, a=((),), b=(1.0,), c=(0.0,))
MIDPOINT = ButcherTableau("midpoint", 2, a=((), (0.5,)), b=(0.0, 1.0), c=(0.0, 0.5))
RK4 = ButcherTableau(
    "rk4", 4,
    a=((), (0.5,), (0.0, 0.5), (0.0, 0.0, 1.0)),
    b=(1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0),
    c=(0.0, 0.5, 0.5, 1.0),
)
METHODS: dict[str, ButcherTableau] = {m.name: m for m in (EULER, MIDPOINT, RK4)}


def get_method(method: str | ButcherTableau) -> ButcherTableau:
    """Look up a tableau by name (``'rk4'``, ``'euler'``, ``'midpoint'``) or pass one through."""
    if isinstance(method, ButcherTableau):
        return method
    if method not in METHODS:
        raise CpgConfigError("integration method", method, f"one of {sorted(METHODS)}")
    return METHODS[method]


class RungeKuttaStepper:
    """Advances a state array in place with one tableau; all scratch is allocated here, once."""

    def __init__(self, method: str | ButcherTableau, shape: tuple[int, ...]) -> None:
        self.method = get_method(method)
        s = self.method.stages
        self._k = np.zeros((s,) + tuple(shape))
        self._k_flat = self._k.reshape(s, -1)
        self._stages = tuple(self._k)                      # views, made once
        self._y_stage = np.zeros(shape)
        self._increment = np.zeros(shape)
        self._increment_flat = self._increment.reshape(-1)
        self._term = np.zeros(shape)
        # Non-zero stage coefficients only (RK4's a is sparse): ((j, a_sj), ...) per stage.
        self._stage_terms = tuple(tuple((self._stages[j], a) for j, a in enumerate(row) if a != 0.0)
                                  for row in self.method.a)
        self._b = np.array(self.method.b)
        self._hb = np.zeros(s)
        self._last_h = 0.0             # h of the last step (h * b is reused while h does not change)
        self.stage_buffers = (self._y_stage,) + self._stages   # arrays f is called with (besides y)

    @property
    def first_stage(self) -> np.ndarray:
        """The buffer of k_1 = f(y): a caller that already evaluated f(y) there may pass ``first_stage_ready``."""
        return self._stages[0]

    def step(self, f: Derivative, y: np.ndarray, h: float, first_stage_ready: bool = False) -> None:
        """y <- y + h * sum_s b_s k_s (in place). ``f(y, out)`` writes dy/dt into ``out``."""
        ys, term, stages = self._y_stage, self._term, self._stages
        if not first_stage_ready:
            f(y, stages[0])            # a[0] is empty for every explicit method
        for s in range(1, len(stages)):
            terms = self._stage_terms[s]
            if not terms:
                f(y, stages[s])
                continue
            kj, a = terms[0]
            np.multiply(kj, h * a, out=ys)
            for kj, a in terms[1:]:
                np.multiply(kj, h * a, out=term)
                np.add(ys, term, out=ys)
            np.add(ys, y, out=ys)
            f(ys, stages[s])
        if h != self._last_h:
            np.multiply(self._b, h, out=self._hb)
            self._last_h = h
        np.dot(self._hb, self._k_flat, out=self._increment_flat)
        np.add(y, self._increment, out=y)
