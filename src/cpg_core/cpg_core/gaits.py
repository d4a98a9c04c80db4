"""Gaits as data: per-leg phase lags read from config/gaits.yaml, validated once.

Leg numbering follows the paper: oscillator 1 = LF, 2 = RF, 3 = RH, 4 = LH (so its walking order "1-3-2-4" is
the lateral-sequence walk LF, RH, RF, LH). A lag is the fraction of a cycle a leg runs behind LF; at lock
theta_leg = theta_LF - 2 pi lag_leg, and the phase-difference matrix of eq. (1) is
dphi_ij = theta_j - theta_i = 2 pi (lag_i - lag_j). Adding a gait is a YAML edit.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from .config import load_yaml
from .errors import CpgConfigError

PAPER_LEGS = ("LF", "RF", "RH", "LH")


@dataclass(frozen=True)
class Gait:
    """One gait: lags (cycle fractions in [0, 1)) of the legs, in the table's leg order."""
    name: str
    lags: tuple[float, ...]
    legs: tuple[str, ...]
    duty_factor: float | None = None
    description: str = ""

    def lag(self, leg: str) -> float:
        return self.lags[self.legs.index(leg)]

    @property
    def pattern(self) -> np.ndarray:
        """Phase of each leg relative to the first (rad): -2 pi lag."""
        return -2.0 * math.pi * np.array(self.lags)

    @property
    def phase_offsets(self) -> np.ndarray:
        """The N x N dphi matrix of eq. (1): dphi_ij = 2 pi (lag_i - lag_j)."""
        lag = np.array(self.lags)
        return 2.0 * math.pi * (lag[:, None] - lag[None, :])


@dataclass(frozen=True)
class GaitTable:
    legs: tuple[str, ...]
    gaits: Mapping[str, Gait]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.gaits)

    def __getitem__(self, name: str) -> Gait:
        return self.get(name)

    def __contains__(self, name: object) -> bool:
        return name in self.gaits

    def get(self, name: Any) -> Gait:
        if not isinstance(name, str) or name not in self.gaits:
            raise CpgConfigError("gait", name, f"one of {list(self.gaits)}")
        return self.gaits[name]


def _lag(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CpgConfigError(where, value, "a finite number in [0, 1) (cycle fraction)")
    if not 0.0 <= value < 1.0:
        raise CpgConfigError(where, value, "a cycle fraction in [0, 1)")
    return float(value)


def gait_table_from_dict(data: Mapping[str, Any], legs: tuple[str, ...] = PAPER_LEGS) -> GaitTable:
    """Validate a gait table given as a dict ``{'gaits': {name: {lags: {leg: lag}, ...}}}``."""
    raw = data.get("gaits") if isinstance(data, Mapping) else None
    if not isinstance(raw, Mapping) or not raw:
        raise CpgConfigError("gaits", raw, "a non-empty mapping of gait name -> {lags: {leg: lag}}")
    gaits: dict[str, Gait] = {}
    for name, spec in raw.items():
        if not isinstance(name, str) or not name.isidentifier():
            raise CpgConfigError("gait name", name, "an identifier such as 'walk'")
        if not isinstance(spec, Mapping):
            raise CpgConfigError(f"gaits.{name}", spec, "a mapping with 'lags'")
        unknown = set(spec) - {"lags", "duty_factor", "description"}
        if unknown:
            raise CpgConfigError(f"gaits.{name}", sorted(unknown), "only the keys lags, duty_factor, description")
        lags = spec.get("lags")
        if not isinstance(lags, Mapping) or set(lags) != set(legs):
            raise CpgConfigError(f"gaits.{name}.lags", lags, f"one lag for each of the legs {list(legs)}")
        values = tuple(_lag(f"gaits.{name}.lags.{leg}", lags[leg]) for leg in legs)
        duty = spec.get("duty_factor")
        if duty is not None:
            if isinstance(duty, bool) or not isinstance(duty, (int, float)) or not 0.0 < duty < 1.0:
                raise CpgConfigError(f"gaits.{name}.duty_factor", duty, "a number in (0, 1)")
            duty = float(duty)
        gaits[name] = Gait(name, values, tuple(legs), duty, str(spec.get("description", "")))
    return GaitTable(tuple(legs), gaits)


def load_gait_table(name_or_path: "GaitTable | str | os.PathLike" = "gaits.yaml",
                    legs: tuple[str, ...] = PAPER_LEGS) -> GaitTable:
    """Load and validate a gait table file (a config name such as ``'gaits.yaml'`` or a path)."""
    if isinstance(name_or_path, GaitTable):
        return name_or_path
    return gait_table_from_dict(load_yaml(name_or_path), tuple(legs))
