"""The tuning file (config/tuning/<gait>.yaml): search space, evaluation conditions, objective, validated.

Schema (every key is checked; an error names the key path and what is allowed):

    study: trot                      # study name in the storage (default: the file's stem)
    gait: trot                       # gait to tune (config/gaits.yaml)
    profile: aibo_ers7               # robot profile
    base_mapping: sim_tuned          # mapping to start from (name or path); trial 0 evaluates its values
    output_mapping: trot_tuned       # name of the written mapping (mapping_<name>.yaml)
    parameters:                      # what the optimiser changes, by YAML path in the mapping
      - name: hind_knee_lead         # Optuna parameter name (default: the first path)
        paths: [gaits.trot.legs.RH.j3.lead_cycles, gaits.trot.legs.LH.j3.lead_cycles]   # or path: one path
        low: -0.1
        high: 0.3
        knots: {frequency_hz: [1.5, 2.5]}   # optional: a schedule, one parameter per knot
                                            # (add amplitude: [..] for a grid, one per knot pair)
    conditions:                      # every trial runs the full cross product of these
      frequency_hz: [1.5, 2.0, 2.5]
      amplitude: [1.0]
      friction: [0.6, 0.9]
      mass_scale: [0.9, 1.1]         # every link's mass and inertia times this
      seeds: [0]                     # start-pose noise seeds
      duration_s: 10.0               # simulated seconds per run
      warmup_s: 2.0                  # metrics ignore this start-up (falls count from 0)
    objective:                       # maximise the worst forward speed over the conditions, subject to:
      max_lag_error_cycles: 0.05     #   every footfall lag within this of the gait table
      max_roll_pitch_rms_deg: 4.0    #   roll and pitch RMS at most this
      speed_rising_with_frequency: false   # optional: speed must not drop from one frequency to the next
      min_mean_duty_factor: 0.55     #   optional: every condition's mean duty factor (over the legs) at least this
      min_foot_duty_factor: 0.1      #   optional: every foot down at least this fraction of every condition
    prune:                           # hopeless trials stop early (Optuna state PRUNED)
      screen_s: 4.0                  # first a short run of the first condition ...
      max_lag_error_cycles: 0.2      # ... pruned if any lag is further off than this, or if it fell;
                                     # every later condition: pruned on a fall
"""
from __future__ import annotations

import copy
import dataclasses
import hashlib
import itertools
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from cpg_core.config import config_dirs, load_yaml
from cpg_core.errors import CpgConfigError, finite
from cpg_core.foot_path import ENDS as FOOT_ENDS
from cpg_core.foot_path import FIELDS as FOOT_FIELDS
from cpg_core.gaits import load_gait_table
from cpg_core.mapping import FIELDS, mapping_file, mapping_from_dict
from cpg_core.profile import RobotProfile, load_robot_profile

TOP_KEYS = ("study", "gait", "profile", "base_mapping", "output_mapping", "parameters", "conditions", "objective",
            "prune")
PARAMETER_KEYS = ("name", "path", "paths", "low", "high", "knots")
CONDITION_KEYS = ("frequency_hz", "amplitude", "friction", "mass_scale", "seeds", "duration_s", "warmup_s")
OBJECTIVE_KEYS = ("max_lag_error_cycles", "max_roll_pitch_rms_deg", "speed_rising_with_frequency",
                  "min_mean_duty_factor", "min_foot_duty_factor")
PRUNE_KEYS = ("screen_s", "max_lag_error_cycles")


@dataclass(frozen=True)
class Condition:
    """One evaluation run: command, ground and robot variation."""
    frequency_hz: float
    amplitude: float
    friction: float
    mass_scale: float
    seed: int

    def label(self) -> str:
        return (f"f {self.frequency_hz:g} Hz, A {self.amplitude:g}, mu {self.friction:g}, "
                f"mass x{self.mass_scale:g}, seed {self.seed}")


@dataclass(frozen=True)
class Parameter:
    """One searched mapping field (possibly tied over several paths), scalar or a schedule over knots."""
    name: str
    paths: tuple[str, ...]
    low: float
    high: float
    frequency_knots: tuple[float, ...] | None = None
    amplitude_knots: tuple[float, ...] | None = None
    held: tuple[tuple[str, float], ...] = ()   # knots not searched: (knot name, value), see at_frequency

    def knot_names(self) -> list[str]:
        """One name per value: the name itself, or one per knot (``name@f2.0`` / ``name@f2.0,a1.0``)."""
        if self.frequency_knots is None:
            return [self.name]
        if self.amplitude_knots is None:
            return [f"{self.name}@f{f:g}" for f in self.frequency_knots]
        return [f"{self.name}@f{f:g},a{a:g}" for a in self.amplitude_knots for f in self.frequency_knots]

    def knot_points(self, frequency_hz: float) -> list[tuple[float, float]]:
        """(frequency, amplitude) of each value, in knot_names order (``frequency_hz``: an unscheduled one's)."""
        return [(f, a) for a in (self.amplitude_knots or (1.0,)) for f in (self.frequency_knots or (frequency_hz,))]

    def optuna_names(self) -> list[str]:
        """The searched values' Optuna names: every knot's but the held ones."""
        held = dict(self.held)
        return [n for n in self.knot_names() if n not in held]

    def value_for(self, params: Mapping[str, float]) -> Any:
        """The mapping value for a trial's parameters: a number, or a schedule dict in the mapping schema."""
        if self.frequency_knots is None:
            return float(params[self.name])
        held = dict(self.held)
        values = [float(held[n]) if n in held else float(params[n]) for n in self.knot_names()]
        spec: dict[str, Any] = {"frequency_hz": list(self.frequency_knots)}
        if self.amplitude_knots is None:
            spec["values"] = values
        else:
            nf = len(self.frequency_knots)
            spec["amplitude"] = list(self.amplitude_knots)
            spec["values"] = [values[i * nf:(i + 1) * nf] for i in range(len(self.amplitude_knots))]
        return spec


@dataclass(frozen=True)
class Objective:
    max_lag_error_cycles: float = 0.05
    max_roll_pitch_rms_deg: float = 4.0
    speed_rising_with_frequency: bool = False
    min_mean_duty_factor: float | None = None
    min_foot_duty_factor: float | None = None


@dataclass(frozen=True)
class Prune:
    screen_s: float = 4.0
    max_lag_error_cycles: float = 0.2


@dataclass(frozen=True)
class TuningSpec:
    source: str
    study: str
    gait: str
    profile: RobotProfile
    base_mapping: str
    base_mapping_data: dict[str, Any]
    output_mapping: str
    parameters: tuple[Parameter, ...]
    conditions: tuple[Condition, ...]
    duration_s: float
    warmup_s: float
    objective: Objective
    prune: Prune
    raw: dict[str, Any]

    def mapping_data(self, params: Mapping[str, float]) -> dict[str, Any]:
        """The base mapping with a trial's parameters written at their paths (a new dict, named output_mapping)."""
        data = self.apply_params(self.base_mapping_data, params)
        data["name"] = self.output_mapping
        return data

    def apply_params(self, mapping_data: Mapping[str, Any], params: Mapping[str, float]) -> dict[str, Any]:
        """A copy of ``mapping_data`` with the parameters' values written at their paths."""
        data = copy.deepcopy(dict(mapping_data))
        for p in self.parameters:
            value = p.value_for(params)
            for path in p.paths:
                set_path(data, path, copy.deepcopy(value))
        return data

    def base_params(self) -> dict[str, float]:
        """The base mapping's values of every parameter (at each knot), clipped to the bounds: trial 0."""
        out: dict[str, float] = {}
        base = mapping_from_dict(self.base_mapping_data, self.profile, source=self.base_mapping)
        resolved = base.for_gait(self.gait)
        for p in self.parameters:
            searched = set(p.optuna_names())
            for name, (f, a) in zip(p.knot_names(), p.knot_points(resolved.frequency_hz)):
                if name in searched:
                    out[name] = min(max(self._base_value(resolved, p.paths[0], f, a), p.low), p.high)
        return out

    def _base_value(self, resolved: Any, path: str, frequency_hz: float, amplitude: float) -> float:
        """The value the base mapping gives the field at ``path`` at one command."""
        keys = path.split(".")
        if "foot_path" in keys:   # a foot-path field (cpg_core.foot_path): its first leg of that end
            end = keys[-2] if keys[-2] in FOOT_ENDS else None
            leg_i = next(i for i, lg in enumerate(self.profile.legs)
                         if end is None or self.profile.is_front(lg) == (end == "front"))
            return float(resolved.foot_path.at(frequency_hz, amplitude).values[FOOT_FIELDS.index(keys[-1]), leg_i])
        leg, role, field = _leaf(path, self.profile)
        k = self.profile.index(self.profile.joint(leg or self.profile.legs[0], role).name)
        point = resolved.at(frequency_hz, amplitude)
        value = {"centre_deg": math.degrees(point.centre[k]),
                 "gain_deg": math.degrees(abs(point.signed_gain[k])),
                 "lead_cycles": float(point.lead_cycles[k])}.get(field)
        return resolved.frequency_hz if value is None else value   # frequency_hz

    def at_frequency(self, frequency_hz: float, midpoints: bool = False) -> "TuningSpec":
        """The study's slice at one commanded frequency (``tune_gait --frequency``): only that frequency's
        conditions, and every frequency schedule cut to its knot there, so the slice searches a third of the
        dimensions; the knots of several slices' best trials make the schedules again (tuning.assemble).

        With ``midpoints`` (``--midpoints``) the schedules keep their other knots, held at the base mapping's
        values, and the slice is also run halfway to each neighbouring frequency: knots tuned apart can each be
        good and still break the gait where they are interpolated, and this scores the knot there too.
        """
        freqs = sorted({c.frequency_hz for c in self.conditions})
        if frequency_hz not in freqs:
            raise CpgConfigError("--frequency", frequency_hz, f"one of the conditions' frequencies {freqs}")
        base = self.base_params() if midpoints else {}
        params = []
        for p in self.parameters:
            if p.frequency_knots is None:
                raise CpgConfigError(f"{self.source}.parameters ({p.name}).knots", None,
                                     "frequency knots on every parameter of a study run --frequency by frequency")
            if frequency_hz not in p.frequency_knots:
                raise CpgConfigError(f"{self.source}.parameters ({p.name}).knots.frequency_hz", list(p.frequency_knots),
                                     f"knots that include the sliced frequency {frequency_hz:g}")
            if midpoints:
                own = [n for n, (f, _) in zip(p.knot_names(), p.knot_points(frequency_hz)) if f == frequency_hz]
                params.append(dataclasses.replace(
                    p, held=tuple((n, base[n]) for n in p.knot_names() if n not in own)))
            else:
                params.append(dataclasses.replace(p, frequency_knots=(frequency_hz,)))
        i = freqs.index(frequency_hz)
        slice_freqs = [frequency_hz]
        if midpoints:
            slice_freqs = sorted([0.5 * (frequency_hz + f) for f in freqs[max(i - 1, 0):i]] + slice_freqs
                                 + [0.5 * (frequency_hz + f) for f in freqs[i + 1:i + 2]])
        own_conditions = [c for c in self.conditions if c.frequency_hz == frequency_hz]
        conditions = tuple(dataclasses.replace(c, frequency_hz=f) for f in slice_freqs for c in own_conditions)
        raw = {**self.raw, "frequency_slice": frequency_hz}
        if midpoints:
            raw["held_knots"] = {n: v for p in params for n, v in p.held}
        return dataclasses.replace(self, study=f"{self.study}_f{frequency_hz:g}{'_mid' if midpoints else ''}",
                                   parameters=tuple(params), conditions=conditions, raw=raw)

    def fingerprint(self) -> str:
        """A hash of what defines the study (space, conditions, objective): a rerun must match it."""
        keys = ("gait", "profile", "base_mapping", "parameters", "conditions", "objective", "prune")
        defining = {k: self.raw.get(k) for k in keys}
        for key in ("frequency_slice", "held_knots"):
            if key in self.raw:
                defining[key] = self.raw[key]
        text = json.dumps(defining, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def set_path(data: dict[str, Any], path: str, value: Any) -> None:
    """Set ``a.b.c`` in nested dicts, creating the missing levels."""
    keys = path.split(".")
    node = data
    for key in keys[:-1]:
        nxt = node.get(key)
        if not isinstance(nxt, dict):
            nxt = node[key] = {}
        node = nxt
    node[keys[-1]] = value


def _leaf(path: str, profile: RobotProfile) -> tuple[str | None, str, str]:
    """(leg or None, role, field) that a mapping path ends in (validated before: see _check_path)."""
    keys = path.split(".")
    field, role = keys[-1], keys[-2]
    leg = keys[-3] if len(keys) >= 3 and keys[-4:-3] == ["legs"] else None
    return leg, role, field


def _check_path(where: str, path: Any, gait: str, profile: RobotProfile) -> str:
    legs, roles = list(profile.legs), sorted({j.role for j in profile.joints})
    allowed = (f"a mapping path [gaits.{gait}.](joints.<role>|legs.<leg>.<role>).<field> with role in {roles}, "
               f"leg in {legs}, field in {[f for f in FIELDS if f != 'polarity']}")
    if not isinstance(path, str):
        raise CpgConfigError(where, path, allowed)
    keys = path.split(".")
    if keys[0] == "gaits" and keys[1:2] != [gait]:
        raise CpgConfigError(where, path, f"a path of the tuned gait (gaits.{gait}...) or a shared one")
    rest = keys[2:] if keys[:2] == ["gaits", gait] else keys
    if rest[:1] == ["foot_path"]:   # a foot-path mapping (cpg_core.foot_path)
        if not ((len(rest) == 2 or (len(rest) == 3 and rest[1] in FOOT_ENDS)) and rest[-1] in FOOT_FIELDS):
            raise CpgConfigError(where, path, f"a foot-path mapping path [gaits.{gait}.]foot_path.[front.|hind.]"
                                              f"<field> with field in {list(FOOT_FIELDS)}")
        return path
    ok = (len(rest) == 3 and rest[0] == "joints" and rest[1] in roles) or \
         (len(rest) == 4 and rest[0] == "legs" and rest[1] in legs and rest[2] in roles)
    if not ok or rest[-1] not in FIELDS or rest[-1] == "polarity":
        raise CpgConfigError(where, path, allowed)
    return path


def _number(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf, allowed: str = "") -> float:
    return finite(where, value, lo, hi, allowed or f"a finite number within [{lo}, {hi}]")


def _numbers(where: str, value: Any, lo: float, hi: float, integer: bool = False) -> tuple[float, ...]:
    allowed = f"a non-empty list of {'integers' if integer else 'numbers'} within [{lo}, {hi}]"
    if not isinstance(value, (list, tuple)) or not value:
        raise CpgConfigError(where, value, allowed)
    out = tuple(_number(f"{where}[{i}]", v, lo, hi, allowed) for i, v in enumerate(value))
    if integer and any(v != int(v) for v in out):
        raise CpgConfigError(where, value, allowed)
    return out


def _knots(where: str, value: Any) -> tuple[float, ...]:
    knots = _numbers(where, value, 1e-6, math.inf)
    if any(b <= a for a, b in zip(knots, knots[1:])):
        raise CpgConfigError(where, value, "strictly increasing knots")
    return knots


def _section(where: str, value: Any, keys: Sequence[str], required: Sequence[str] = ()) -> dict[str, Any]:
    if value is None and not required:
        return {}
    if not isinstance(value, Mapping):
        raise CpgConfigError(where, value, f"a mapping with keys among {list(keys)}")
    unknown = sorted(set(value) - set(keys))
    if unknown:
        raise CpgConfigError(f"{where}.{unknown[0]}", value[unknown[0]], f"one of the keys {list(keys)}")
    missing = [k for k in required if k not in value]
    if missing:
        raise CpgConfigError(f"{where}.{missing[0]}", None, "a value (this key is required)")
    return dict(value)


def _parameter(where: str, raw: Any, gait: str, profile: RobotProfile) -> Parameter:
    spec = _section(where, raw, PARAMETER_KEYS, ("low", "high"))
    if ("path" in spec) == ("paths" in spec):
        raise CpgConfigError(f"{where}.paths", spec.get("paths", spec.get("path")), "either path: P or paths: [P, ...]")
    paths = [spec["path"]] if "path" in spec else spec["paths"]
    if not isinstance(paths, list) or not paths:
        raise CpgConfigError(f"{where}.paths", paths, "a non-empty list of mapping paths")
    paths = [_check_path(f"{where}.paths[{i}]", p, gait, profile) for i, p in enumerate(paths)]
    fields = {p.split(".")[-1] for p in paths}
    if len(fields) != 1:
        raise CpgConfigError(f"{where}.paths", paths, "paths of one field (tied parameters share a value)")
    low, high = _number(f"{where}.low", spec["low"]), _number(f"{where}.high", spec["high"])
    if not low < high:
        raise CpgConfigError(f"{where}.high", high, f"a bound > low ({low})")
    field = fields.pop()
    if field == "gain_deg" and low < 0:
        raise CpgConfigError(f"{where}.low", low, "a gain bound >= 0 degrees")
    if field == "lead_cycles" and (low < -1 or high > 1):
        raise CpgConfigError(f"{where}.low", (low, high), "lead bounds within [-1, 1] cycles")
    if field == "lead_cycles" and any(p.split(".")[-2] == "j1" for p in paths):
        raise CpgConfigError(f"{where}.paths", paths, "no j1 lead (J1 is its leg's phase reference)")
    fk = ak = None
    if spec.get("knots") is not None:
        knots = _section(f"{where}.knots", spec["knots"], ("frequency_hz", "amplitude"), ("frequency_hz",))
        fk = _knots(f"{where}.knots.frequency_hz", knots["frequency_hz"])
        if knots.get("amplitude") is not None:
            ak = _knots(f"{where}.knots.amplitude", knots["amplitude"])
    name = spec.get("name", paths[0])
    if not isinstance(name, str) or not name or "@" in name:
        raise CpgConfigError(f"{where}.name", name, "a non-empty parameter name without '@'")
    return Parameter(name, tuple(paths), low, high, fk, ak)


def find_tuning_file(name_or_path: str | os.PathLike) -> Path:
    """A tuning file by path, or by name (``trot`` -> tuning/trot.yaml in the config folders)."""
    path = Path(name_or_path)
    if path.is_file():
        return path
    stem = path.name if path.suffix in (".yaml", ".yml") else f"{path.name}.yaml"
    for directory in config_dirs():
        candidate = directory / "tuning" / stem
        if candidate.is_file():
            return candidate
    raise CpgConfigError("tuning file", str(name_or_path),
                         "an existing YAML file, or a name found as tuning/<name>.yaml in: "
                         + ", ".join(str(d) for d in config_dirs()))


def load_tuning_spec(name_or_path: str | os.PathLike) -> TuningSpec:
    """Load and validate a tuning file (schema in the module docstring)."""
    path = find_tuning_file(name_or_path)
    return tuning_spec_from_dict(load_yaml(path), source=path.name, default_study=path.stem)


def tuning_spec_from_dict(data: Any, source: str = "tuning", default_study: str = "tuning") -> TuningSpec:
    top = _section(source, data, TOP_KEYS, ("gait", "base_mapping", "parameters", "conditions"))
    profile = load_robot_profile(top.get("profile", "aibo_ers7"))
    table = load_gait_table("gaits.yaml")
    gait = top["gait"]
    if gait not in table.names:
        raise CpgConfigError(f"{source}.gait", gait, f"one of {list(table.names)}")
    study = top.get("study", default_study)
    output = top.get("output_mapping", f"{gait}_tuned")
    for key, value in (("study", study), ("output_mapping", output)):
        if not isinstance(value, str) or not value.replace("_", "").replace("-", "").isalnum():
            raise CpgConfigError(f"{source}.{key}", value, "a name of letters, digits, '_' and '-'")
    base = top["base_mapping"]
    if not isinstance(base, str) or not base:
        raise CpgConfigError(f"{source}.base_mapping", base, "a mapping name (e.g. sim_tuned) or a YAML path")
    base_data = load_yaml(mapping_file(base))
    raw_params = top["parameters"]
    if not isinstance(raw_params, list) or not raw_params:
        raise CpgConfigError(f"{source}.parameters", raw_params, "a non-empty list of parameters")
    params = tuple(_parameter(f"{source}.parameters[{i}]", p, gait, profile) for i, p in enumerate(raw_params))
    names = [n for p in params for n in p.optuna_names()]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise CpgConfigError(f"{source}.parameters", dup, "distinct parameter names")
    cond = _section(f"{source}.conditions", top["conditions"], CONDITION_KEYS, ("frequency_hz", "duration_s"))
    freqs = _numbers(f"{source}.conditions.frequency_hz", cond["frequency_hz"], 0.1, 5.0)
    amps = _numbers(f"{source}.conditions.amplitude", cond.get("amplitude", [1.0]), 0.1, 1.5)
    frictions = _numbers(f"{source}.conditions.friction", cond.get("friction", [0.9]), 0.0, 10.0)
    masses = _numbers(f"{source}.conditions.mass_scale", cond.get("mass_scale", [1.0]), 0.1, 10.0)
    seeds = _numbers(f"{source}.conditions.seeds", cond.get("seeds", [0]), 0, 2**31, integer=True)
    duration = _number(f"{source}.conditions.duration_s", cond["duration_s"], 0.5, 3600.0)
    warmup = _number(f"{source}.conditions.warmup_s", cond.get("warmup_s", min(2.0, duration / 4)), 0.0,
                     duration, f"a warm-up within [0, duration_s = {duration}]")
    if warmup >= duration:
        raise CpgConfigError(f"{source}.conditions.warmup_s", warmup, f"a warm-up shorter than duration_s ({duration})")
    conditions = tuple(Condition(f, a, mu, m, int(s))
                       for f, a, mu, m, s in itertools.product(freqs, amps, frictions, masses, seeds))
    obj = _section(f"{source}.objective", top.get("objective"), OBJECTIVE_KEYS)
    objective = Objective(
        _number(f"{source}.objective.max_lag_error_cycles", obj.get("max_lag_error_cycles", 0.05), 0.0, 0.5),
        _number(f"{source}.objective.max_roll_pitch_rms_deg", obj.get("max_roll_pitch_rms_deg", 4.0), 0.0, 90.0),
        bool(obj.get("speed_rising_with_frequency", False)),
        *(None if obj.get(key) is None else _number(f"{source}.objective.{key}", obj[key], 0.0, 1.0)
          for key in ("min_mean_duty_factor", "min_foot_duty_factor")))
    if not isinstance(obj.get("speed_rising_with_frequency", False), bool):
        raise CpgConfigError(f"{source}.objective.speed_rising_with_frequency",
                             obj["speed_rising_with_frequency"], "true or false")
    pr = _section(f"{source}.prune", top.get("prune"), PRUNE_KEYS)
    prune = Prune(_number(f"{source}.prune.screen_s", pr.get("screen_s", min(4.0, duration)), 0.0, duration,
                          f"a screening run within [0, duration_s = {duration}] s (0: none)"),
                  _number(f"{source}.prune.max_lag_error_cycles", pr.get("max_lag_error_cycles", 0.2), 0.0, 0.5))
    spec = TuningSpec(source, study, gait, profile, base, base_data, output, params, conditions, duration, warmup,
                      objective, prune, dict(top))
    # Every path must give a valid mapping: try the bounds' midpoints (errors name the mapping's key path).
    mid = {n: 0.5 * (p.low + p.high) for p in params for n in p.optuna_names()}
    try:
        mapping_from_dict(spec.mapping_data(mid), profile, source=f"{source} -> mapping")
    except CpgConfigError as exc:
        raise CpgConfigError(f"{source}.parameters -> {exc.parameter}", exc.value, exc.allowed) from None
    return spec
