"""Command ``assemble_mapping``: join the frequency slices of tuning studies into one mapping with schedules.

``tune_gait GAIT --frequency F`` tunes the values at knot F of every schedule of config/tuning/GAIT.yaml (study
``<study>_f<F>`` in ``<reports>/<study>_f<F>/``). This writes, for every tuning file given, each knot's values from
its slice's best trial (the feasible one with the highest worst speed, else the one closest to feasible), or the
base mapping's values at a knot whose slice has no study, into the base mapping:

    assemble_mapping trot walk --base sim_gaits --output config/mapping_sim_gaits.yaml
    assemble_mapping trot --trial trot_f2.5=41 ...        # another trial of one slice
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError
from cpg_core.mapping import mapping_file

from .space import TuningSpec, load_tuning_spec

DECIMALS = 4   # written values (as many as the hand-written mappings: a base value is copied exactly)


@dataclass(frozen=True)
class SliceResult:
    """What one frequency slice contributes: its knot values and where they came from."""
    frequency_hz: float
    params: dict[str, float]      # Optuna names at this knot (name@f<F>...)
    origin: str                   # for the mapping's header


def knot_params(spec: TuningSpec, slices: Sequence[SliceResult]) -> dict[str, float]:
    """Every Optuna name of the full (unsliced) spec: the slices' values over the base mapping's (trial 0)."""
    params = spec.base_params()
    for s in slices:
        expected = [n for p in spec.at_frequency(s.frequency_hz).parameters for n in p.optuna_names()]
        missing = [n for n in expected if n not in s.params]
        if missing:
            raise CpgConfigError(f"slice {spec.study} at {s.frequency_hz:g} Hz", missing[0],
                                 f"a value for every parameter of {spec.source} at that knot")
        params.update({n: float(s.params[n]) for n in expected})
    return {n: round(v, DECIMALS) for n, v in params.items()}


def assemble(base_data: Mapping[str, Any], parts: Sequence[tuple[TuningSpec, Sequence[SliceResult]]]) -> dict[str, Any]:
    """``base_data`` with each tuning spec's schedules written from its slices (later parts win on shared paths)."""
    data = dict(base_data)
    for spec, slices in parts:
        data = spec.apply_params(data, knot_params(spec, slices))
    return data


def slice_from_study(spec: TuningSpec, frequency_hz: float, reports: Path,
                     trial_number: int | None = None) -> SliceResult | None:
    """The slice's chosen trial from its journal under ``reports`` (None when the slice was never run)."""
    import optuna

    from .study import JOURNAL_NAME, best_trial, feasible, open_storage
    sliced = spec.at_frequency(frequency_hz)
    journal = reports / sliced.study / JOURNAL_NAME
    if not journal.is_file():
        return None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.load_study(study_name=sliced.study, storage=open_storage(str(journal)))
    trial = best_trial(study) if trial_number is None else study.trials[trial_number]
    if trial is None:
        return None
    a = trial.user_attrs
    n = sum(t.state.is_finished() for t in study.get_trials(deepcopy=False))
    origin = (f"{sliced.study}: trial {trial.number} of {n} ({'feasible' if feasible(trial) else 'INFEASIBLE'}), "
              + (f"pruned ({a.get('pruned', '')})" if trial.value is None else f"worst v {trial.value:+.3f} m/s")
              + f", lag err {a.get('lag_error_worst', float('nan')):.3f}, "
              f"roll/pitch RMS {a.get('roll_pitch_rms_worst_deg', float('nan')):.1f} deg")
    return SliceResult(frequency_hz, {k: float(v) for k, v in trial.params.items()}, origin)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="assemble_mapping", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tuning_files", nargs="+", help="tuning YAMLs (paths, or NAME for config/tuning/NAME.yaml)")
    p.add_argument("--base", required=True, help="mapping to write into (name or path)")
    p.add_argument("--output", required=True, help="mapping YAML to write")
    p.add_argument("--reports", default="reports/tuning", help="folder of the slice studies (default reports/tuning)")
    p.add_argument("--trial", action="append", default=[], metavar="STUDY=N",
                   help="use trial N of slice study STUDY (e.g. trot_f2.5=41) instead of its best")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        picks: dict[str, int] = {}
        for item in args.trial:
            study, _, number = item.partition("=")
            if not number.isdigit():
                raise CpgConfigError("--trial", item, "STUDY=N with N a trial number")
            picks[study] = int(number)
        base = load_yaml(mapping_file(args.base))
        parts, header = [], [f"Assembled by assemble_mapping from {args.base} and the slice studies in {args.reports}:"]
        for name in args.tuning_files:
            spec = load_tuning_spec(name)
            slices = []
            for f in sorted({c.frequency_hz for c in spec.conditions}):
                s = slice_from_study(spec, f, Path(args.reports), picks.get(spec.at_frequency(f).study))
                origin = s.origin if s else "no study: the base mapping's values"
                header.append(f"- {spec.gait} at {f:g} Hz: {origin}")
                if s:
                    slices.append(s)
            parts.append((spec, slices))
        data = assemble(base, parts)
        from .output import write_mapping_file
        out = write_mapping_file(data, header, args.output, parts[0][0].profile)
    except CpgConfigError as exc:
        print(f"assemble_mapping: {exc}", file=sys.stderr)
        return 2
    print("\n".join(header) + f"\nassemble_mapping: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
