"""Foot-path output mapping: each leg's oscillator phase drives its foot along a locus in the trunk frame, and
closed-form inverse kinematics (cpg_core.kinematics) turns the four feet into the 12 joint targets.

Why. The paper's eq. (4) maps every joint to a sinusoid; where a foot then touches down depends on how the trunk
rolls and pitches over the legs, so the footfall pattern drifts off the gait table as soon as the command or the
ground changes. Here the CPG keeps the rhythm and the gait's phase pattern (the network is unchanged), and the
locus decides when a foot is on the ground: it lands at a fixed phase of its leg's J1 oscillator, on a stance
line at a fixed height under the hip, steeply, so a small change of trunk height moves the touchdown little.
This is the pattern-formation layer of Bellegarda and Ijspeert's CPG-RL (2022), with a duty factor of its own.

The locus of one leg, phase psi in [0, 1) cycles, psi = theta_J1 / 2 pi + touchdown_phase_cycles, 0 = touchdown:
- stance (psi < duty_factor, s = psi / duty): x = neutral + L (1/2 - s), a straight line backwards at
  z = -stance_height - ground_press sin(pi s) (it presses into the ground a little mid-stance);
- swing (s = (psi - duty) / (1 - duty)): x = neutral + L (s - sin(2 pi s) / (2 pi) - 1/2), a cycloid forwards that
  starts and ends at rest, z = -stance_height + step_height (1 - |2 s - 1| ** lift_exponent).
L = step_length x (r / R_ref) x the steering's stride scale of the leg's J1 (so the amplitude command and the
turn differential scale the stride, and a stop folds the legs into the stance pose); step_height and ground_press
scale with min(r / R_ref, 1). With ``turn_sweep`` > 0 a turn differential also sweeps the feet sideways along
the rotation it asks for (`FootPathMapper.feet`), so the stride turns instead of only lengthening on one side.
With ``sway_m`` > 0 the trunk leans away from each swinging foot (every foot shifts towards that foot's hip),
so it stays over the feet that carry it (`FootPathMapper._sway`); it scales like step_height.
x is forward in the trunk frame for every leg, relative to the leg's hip; y = lateral_m outward of the hip.

Schema, in a mapping file, instead of ``joints``/``legs`` (any field may be a schedule, as in cpg_core.mapping):

    foot_path:                     # every leg
      duty_factor: 0.5
      front: {neutral_x_m: 0.03, stance_height_m: 0.10}     # the front legs (profile leg_layout)
      hind: {neutral_x_m: -0.04, stance_height_m: 0.10}
    gaits:
      walk: {frequency_hz: 2.0, foot_path: {duty_factor: 0.65, hind: {step_height_m: 0.03}}}

Fields left out take FIELD_DEFAULTS (sway_m: 0).
Layering (later wins, field by field): foot_path < foot_path.<end> < gaits.<gait>.foot_path <
gaits.<gait>.foot_path.<end>. Every field must be set for every leg after layering.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np

from .errors import CpgConfigError, finite
from .kinematics import LegChains, load_leg_geometries
from .profile import RobotProfile

# field -> (rule for a value, what is allowed)
FIELD_RULES: dict[str, tuple[Callable[[float], bool], str]] = {
    "neutral_x_m": (lambda v: abs(v) <= 1.0, "metres forward of the hip (negative: behind), within [-1, 1]"),
    "lateral_m": (lambda v: abs(v) <= 1.0, "metres outward of the hip, within [-1, 1]"),
    "stance_height_m": (lambda v: 0.0 < v <= 2.0, "the hip's height above the stance line, in (0, 2] m"),
    "step_length_m": (lambda v: 0.0 <= v <= 2.0, "a stride length in [0, 2] m"),
    "step_height_m": (lambda v: 0.0 <= v <= 1.0, "a swing height in [0, 1] m"),
    "ground_press_m": (lambda v: 0.0 <= v <= 0.1, "a depth in [0, 0.1] m"),
    "duty_factor": (lambda v: 0.1 <= v <= 0.9, "a stance fraction of the cycle within [0.1, 0.9]"),
    "lift_exponent": (lambda v: 1.0 <= v <= 20.0, "an exponent within [1, 20] (2: parabola, larger: flatter top)"),
    "touchdown_phase_cycles": (lambda v: -1.0 <= v <= 1.0, "a phase in cycles within [-1, 1]"),
    "turn_sweep": (lambda v: 0.0 <= v <= 2.0, "a fraction within [0, 2] of the rotation a turn differential asks "
                                               "for (0: the feet only lengthen and shorten their strides)"),
    "sway_m": (lambda v: 0.0 <= v <= 0.1, "how far the trunk leans away from this foot while it swings, in "
                                          "[0, 0.1] m"),
}
FIELDS = tuple(FIELD_RULES)
FIELD_DEFAULTS = {"sway_m": 0.0}   # fields a file may leave out (added later; 0 keeps older files' motion)
ENDS = ("front", "hind")
_F = {f: i for i, f in enumerate(FIELDS)}
_EPS_S = 1e-4   # time step of the numerical joint velocity (the locus is differentiated along the state's motion)


def check_field(where: str, field: str, value: Any) -> float:
    """One value of a foot-path field, checked against its rule."""
    rule, allowed = FIELD_RULES[field]
    v = finite(where, value)
    if not rule(v):
        raise CpgConfigError(where, v, allowed)
    return v


@dataclass(frozen=True)
class FootPathPoint:
    """A gait's foot path at one command: values (fields, legs) and their sensitivities to the command."""
    values: np.ndarray
    d_df: np.ndarray     # per Hz
    d_da: np.ndarray     # per unit amplitude


@dataclass(frozen=True)
class ResolvedFootPath:
    """One gait's foot path in the profile's leg order (schedules kept: ``at`` evaluates them)."""
    values: np.ndarray                                  # (fields, legs) at the gait's frequency, amplitude 1
    schedules: tuple[tuple[int, int, Any], ...] = ()    # (field index, leg index, cpg_core.mapping.Schedule)

    @property
    def scheduled(self) -> bool:
        return bool(self.schedules)

    def at(self, frequency_hz: float, amplitude: float) -> FootPathPoint:
        values, d_df, d_da = self.values.copy(), np.zeros_like(self.values), np.zeros_like(self.values)
        for f, leg, sched in self.schedules:
            values[f, leg], d_df[f, leg], d_da[f, leg] = sched.evaluate(frequency_hz, amplitude)
        return FootPathPoint(values, d_df, d_da)


def resolve_foot_path(where: str, layers: list[tuple[str, Any]], profile: RobotProfile,
                      frequency_hz: float, field_value: Callable[[str, str, Any], Any]) -> ResolvedFootPath:
    """Layer the ``foot_path`` sections (``(where, section)`` from the file's top down) into one gait's path.

    ``field_value(where, field, value)`` turns a YAML value into a float or a Schedule (cpg_core.mapping does
    the schedules, so both mapping kinds share one schedule syntax).
    """
    per_leg: list[dict[str, Any]] = [dict(FIELD_DEFAULTS) for _ in profile.legs]
    allowed = set(FIELDS) | set(ENDS)
    for at, section in layers:
        if section is None:
            continue
        if not isinstance(section, Mapping) or not set(section) <= allowed:
            raise CpgConfigError(at, section, f"a mapping with keys among {list(FIELDS) + list(ENDS)}")
        for key, value in section.items():   # a layer's fields for every leg first, its ends override them
            if key not in ENDS:
                v = field_value(f"{at}.{key}", key, value)
                for leg_fields in per_leg:
                    leg_fields[key] = v
        for end in ENDS:
            fields = section.get(end)
            if fields is None:
                continue
            if not isinstance(fields, Mapping) or not set(fields) <= set(FIELDS):
                raise CpgConfigError(f"{at}.{end}", fields, f"a mapping with keys among {list(FIELDS)}")
            for leg_i, leg in enumerate(profile.legs):
                if profile.is_front(leg) == (end == "front"):
                    for field, v in fields.items():
                        per_leg[leg_i][field] = field_value(f"{at}.{end}.{field}", field, v)
    values = np.zeros((len(FIELDS), len(profile.legs)))
    schedules = []
    for leg_i, leg in enumerate(profile.legs):
        missing = [f for f in FIELDS if f not in per_leg[leg_i]]
        if missing:
            raise CpgConfigError(f"{where} {leg}", sorted(per_leg[leg_i]), f"the fields {missing} as well")
        for field, v in per_leg[leg_i].items():
            if hasattr(v, "evaluate"):
                schedules.append((_F[field], leg_i, v))
                v = v.evaluate(frequency_hz, 1.0)[0]
            values[_F[field], leg_i] = v
    values.setflags(write=False)
    return ResolvedFootPath(values, tuple(schedules))


class FootPathMapper:
    """Oscillator state -> joint targets through the foot loci and inverse kinematics of one robot."""

    def __init__(self, profile: RobotProfile, j1_oscillator: np.ndarray) -> None:
        geoms = load_leg_geometries(None, profile)
        self.chains = LegChains([geoms[leg] for leg in profile.legs])
        self.j1 = np.asarray(j1_oscillator, dtype=int)                      # per leg: its J1 oscillator index
        self.joint_index = np.array([[profile.index(profile.joint(leg, r).name) for r in ("j1", "j2", "j3")]
                                     for leg in profile.legs])             # (legs, 3) -> profile order
        self.side = np.array([profile.side_sign(leg) for leg in profile.legs])
        self._right, self._left = self.side < 0, self.side > 0
        self._n = len(profile.joints)
        hips = self.chains.hip[:, :2] - np.mean(self.chains.hip[:, :2], axis=0)
        self._outward = hips / np.linalg.norm(hips, axis=1, keepdims=True)   # (legs, 2) trunk centre -> hip

    def joints(self, values: np.ndarray, phase_cycles: np.ndarray, stride: np.ndarray,
               lift: np.ndarray, sweep: np.ndarray | float = 0.0) -> tuple[np.ndarray, int]:
        """(joint angles in profile order, feet out of reach) for the loci ``values`` (fields, legs) at leg
        phases (cycles), stride scales, lift scales and turn sweeps (per leg; see `feet`). Every argument may
        have leading axes (e.g. (fields, copies, legs) and (copies, legs)): then so do the angles, and the count
        is over all copies."""
        angles, out = self._solve(values, phase_cycles, stride, lift, sweep)
        return angles, int(np.count_nonzero(out))

    def _solve(self, values: np.ndarray, phase_cycles: np.ndarray, stride: np.ndarray, lift: np.ndarray,
               sweep: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """(joint angles in profile order, out-of-reach mask per foot) for `feet`'s arguments."""
        q, out = self.chains.inverse(self.feet(values, phase_cycles, stride, lift, sweep))
        angles = np.empty(q.shape[:-2] + (self._n,))
        angles[..., self.joint_index] = q
        return angles, out

    def feet(self, values: np.ndarray, phase_cycles: np.ndarray, stride: np.ndarray,
             lift: np.ndarray, sweep: np.ndarray | float = 0.0) -> np.ndarray:
        """Body-frame foot positions (legs, 3) m (with the arguments' leading axes in front, if any).

        ``sweep`` turns the stride: a turn differential k (right strides 1 + k, left 1 - k) asks the trunk to
        rotate by k L / |y| per stance about its centre (|y| the foot's distance from the midline); with
        sweep = k, every foot also moves sideways by that rotation, x / |y| k L over the stride (front feet one
        way, hind feet the other), scaled by the leg's ``turn_sweep``."""
        v = values
        duty = v[_F["duty_factor"]]
        psi = np.mod(phase_cycles + v[_F["touchdown_phase_cycles"]], 1.0)
        stance = psi < duty
        s = np.where(stance, psi / duty, (psi - duty) / (1.0 - duty))
        along = np.where(stance, 0.5 - s, s - np.sin(2.0 * math.pi * s) / (2.0 * math.pi) - 0.5)   # +-1/2
        dx = along * v[_F["step_length_m"]] * stride
        arch = 1.0 - np.abs(2.0 * s - 1.0) ** v[_F["lift_exponent"]]
        dz = np.where(stance, -v[_F["ground_press_m"]] * np.sin(math.pi * s), v[_F["step_height_m"]] * arch) * lift
        hip = self.chains.hip
        x = hip[:, 0] + v[_F["neutral_x_m"]]
        half_width = np.abs(hip[:, 1]) + v[_F["lateral_m"]]
        dy = along * v[_F["step_length_m"]] * v[_F["turn_sweep"]] * sweep * x / half_width
        sway = self._sway(v, psi, duty, lift)
        return np.stack([x + dx + sway[..., 0:1], hip[:, 1] + self.side * v[_F["lateral_m"]] + dy + sway[..., 1:2],
                         hip[:, 2] - v[_F["stance_height_m"]] + dz], axis=-1)

    def _sway(self, v: np.ndarray, psi: np.ndarray, duty: np.ndarray, lift: np.ndarray) -> np.ndarray:
        """The trunk's lean away from the swinging feet, as a shift (x, y) of every foot in the trunk frame (one
        per copy if the arguments have leading axes).

        Why: with a foot in the air the trunk's centre sits on the edge of the other feet's support (a diagonal
        in the walk, a side in the pace, an end in the bound), so it tips onto the swinging foot and lands it
        early. Moving every foot towards the swinging one's hip by ``sway_m`` x a raised-cosine window centred on
        mid-swing, twice the swing long (at most a cycle), leans the trunk back over its support first."""
        sway = v[_F["sway_m"]]
        if not sway.any():   # most gaits: skip the window on the tick's path
            return np.zeros(psi.shape[:-1] + (2,))
        swing = 1.0 - duty
        half = np.minimum(swing, 0.5)
        d = np.mod(psi - (duty + swing / 2.0) + 0.5, 1.0) - 0.5             # cycles from mid-swing, [-1/2, 1/2)
        window = np.where(np.abs(d) < half, np.cos(0.5 * math.pi * d / half) ** 2, 0.0)
        return (sway * window * lift) @ self._outward

    def stance_pose(self, values: np.ndarray) -> np.ndarray:
        """Joint angles with every foot at its neutral point on the stance line (the stop pose)."""
        zero = np.zeros(len(self.j1))
        return self.joints(values, zero, zero, zero)[0]

    def targets(self, values: np.ndarray, d_values: np.ndarray, theta: np.ndarray, thdot: np.ndarray,
                r: np.ndarray, rdot: np.ndarray, r_ref: float, stride: np.ndarray,
                d_stride: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        """(positions, velocities, feet out of reach) from the oscillators (theta, r and their rates, all
        oscillators) and the loci with their rate of change ``d_values`` (a switch's blend, a moving command).

        The velocity is the locus differentiated along the state's motion (a step of _EPS_S), so the phase, the
        amplitude, the blend and the steering all contribute, as in the sinusoidal mapping's analytic one."""
        j1 = self.j1
        phase, rate = theta[j1] / (2.0 * math.pi), thdot[j1] / (2.0 * math.pi)
        amp, amp_rate = r[j1] / r_ref, rdot[j1] / r_ref
        turn, d_turn = self.turn(stride), self.turn(d_stride)
        amp2 = amp + _EPS_S * amp_rate
        # the state now and _EPS_S ahead as two copies of the legs, solved in one pass (half the numpy calls)
        angles, out = self._solve(
            np.stack([values, values + _EPS_S * d_values], axis=1), np.stack([phase, phase + _EPS_S * rate]),
            np.stack([amp * stride, amp2 * (stride + _EPS_S * d_stride)]),
            np.stack([np.minimum(amp, 1.0), np.minimum(amp2, 1.0)]),
            np.stack([amp * turn, amp2 * (turn + _EPS_S * d_turn)]))
        return angles[0], (angles[1] - angles[0]) / _EPS_S, int(np.count_nonzero(out[0]))

    def turn(self, stride: np.ndarray) -> float:
        """The turn differential k of per-leg stride scales: (mean right - mean left) / 2 (positive: left)."""
        return float(np.mean(stride[self._right]) - np.mean(stride[self._left])) / 2.0
