"""What a study leaves behind: the best mapping as a loadable mapping YAML with provenance, and the report folder.

Report folder: summary.md (best trial, per-condition table, study counts), best_trial.json, history.png
(optimisation history), constraints.png (worst speed against worst lag error, feasible or not: the constraint
view), importances.png (parameter importances), best_gait.png (the best trial's gait diagram and body path).
"""
from __future__ import annotations

import datetime as dt
import json
import math
import warnings
from pathlib import Path
from typing import Any

import optuna
import yaml
from optuna.trial import FrozenTrial, TrialState

from cpg_core.mapping import mapping_from_dict

from ..report import plot_gait
from .evaluate import SimPool, constraint_names, run_condition
from .space import TuningSpec
from .study import best_trial, constraints_of, feasible


def trial_params(spec: TuningSpec, trial: FrozenTrial) -> dict[str, float]:
    return {n: float(trial.params[n]) for p in spec.parameters for n in p.optuna_names()}


def provenance(spec: TuningSpec, study: optuna.Study, trial: FrozenTrial, location: str) -> list[str]:
    a = trial.user_attrs
    conds = sorted({(c.frequency_hz, c.amplitude, c.friction, c.mass_scale, c.seed) for c in spec.conditions})
    axes = {name: sorted({c[i] for c in conds}) for i, name in
            enumerate(("frequency_hz", "amplitude", "friction", "mass_scale", "seed"))}
    lines = [f"Written by tune_gait (sim_bridge.tuning) on {dt.datetime.now(dt.timezone.utc):%Y-%m-%d %H:%M UTC}.",
             f"Study '{study.study_name}' in {location}, trial {trial.number} of "
             f"{len(study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.PRUNED)))} finished; "
             f"tuning file {spec.source}; base mapping {spec.base_mapping}; gait {spec.gait}.",
             f"Feasible: {'yes' if feasible(trial) else 'NO (no trial met every constraint; this is the closest)'}.",
             f"Objective: worst forward speed {trial.value:+.3f} m/s; worst lag error "
             f"{a.get('lag_error_worst', math.nan):.3f} cycle (bound {spec.objective.max_lag_error_cycles:g}); "
             f"worst roll/pitch RMS {a.get('roll_pitch_rms_worst_deg', math.nan):.2f} deg "
             f"(bound {spec.objective.max_roll_pitch_rms_deg:g}); "
             f"falls {a.get('falls', '-')}; mean cost of transport {a.get('cost_of_transport_mean', math.nan):.2f}.",
             f"Conditions ({len(conds)} runs of {spec.duration_s:g} s, warm-up {spec.warmup_s:g} s): "
             + "; ".join(f"{k} {v}" for k, v in axes.items()) + "."]
    lines.append("Parameters: " + ", ".join(f"{k} = {v:.4g}" for k, v in trial_params(spec, trial).items()) + ".")
    held = [f"{n} = {v:.4g}" for p in spec.parameters for n, v in p.held]
    if held:
        lines.append("Held at the base mapping's values (tune_gait --midpoints): " + ", ".join(held) + ".")
    return lines


def write_mapping(spec: TuningSpec, study: optuna.Study, trial: FrozenTrial, path: str | Path, location: str) -> Path:
    """The trial's mapping (base mapping + its parameters) as a mapping YAML whose header says where it came from."""
    data = spec.mapping_data(trial_params(spec, trial))
    data["name"] = spec.output_mapping
    data["description"] = (f"{spec.gait} tuned by tune_gait from {spec.base_mapping} "
                           f"(study {study.study_name}, trial {trial.number})")
    return write_mapping_file(data, provenance(spec, study, trial, location), path, spec.profile)


def write_mapping_file(data: dict[str, Any], header: list[str], path: str | Path, profile: Any) -> Path:
    """A mapping YAML with ``header`` as its comment block; refuses (CpgConfigError) what would not load."""
    mapping_from_dict(data, profile, source=str(data.get("name", path)))   # what is written must load
    ordered = {k: data[k] for k in ("name", "description", "profile", "frequency_hz", "joints", "legs", "foot_path",
                                    "gaits") if k in data}
    text = "".join(f"# {line}\n" for line in header)
    text += ("# Schema: see cpg_core/foot_path.py (foot-path mappings) or mapping_paper.yaml (joint mappings); "
             "schedules: values at frequency knots, linear, clamped at the ends.\n" if "foot_path" in data else
             "# Schema: see mapping_paper.yaml (schedules: values at frequency knots, linear, clamped at the ends).\n")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text + yaml.safe_dump(ordered, sort_keys=False, default_flow_style=None, width=110),
                   encoding="utf-8")
    return out


def _save(fig_or_ax: Any, path: Path) -> None:
    import matplotlib.pyplot as plt
    fig = fig_or_ax.get_figure() if hasattr(fig_or_ax, "get_figure") else fig_or_ax
    if hasattr(fig, "figure") and fig.figure is not None:
        fig = fig.figure
    fig.set_size_inches(8, 4.5)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def constraint_view(spec: TuningSpec, study: optuna.Study, path: Path) -> None:
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    done = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    for ok, colour, label in ((True, "tab:green", "feasible"), (False, "tab:red", "infeasible")):
        pts = [(float(t.user_attrs.get("lag_error_worst", math.nan)), float(t.value)) for t in done
               if feasible(t) == ok and t.value is not None]
        if pts:
            xs, ys = zip(*pts)
            ax.scatter(xs, ys, c=colour, s=18, label=label)
    best = best_trial(study)
    if best is not None and best.value is not None:
        ax.scatter([float(best.user_attrs.get("lag_error_worst", math.nan))], [best.value], marker="*", s=160, c="k",
                   label=f"best (trial {best.number})")
    ax.axvline(spec.objective.max_lag_error_cycles, color="0.4", ls="--", lw=1, label="lag bound")
    pruned = len(study.get_trials(deepcopy=False, states=(TrialState.PRUNED,)))
    ax.set_xlabel("worst footfall-lag error over the conditions (cycle)")
    ax.set_ylabel("worst forward speed (m/s)")
    ax.set_title(f"study {study.study_name}: {len(done)} complete, {pruned} pruned (not shown)", fontsize=10)
    ax.legend(fontsize=8)
    _save(fig, path)


def write_report(spec: TuningSpec, study: optuna.Study, report_dir: str | Path, location: str,
                 mapping_path: Path | None, plots: bool = True, gait_plot: bool = True) -> list[str]:
    """summary.md, best_trial.json and the PNGs; returns the notes of plots that could not be drawn."""
    import matplotlib
    matplotlib.use("Agg")
    import optuna.visualization.matplotlib as ovm
    out = Path(report_dir)
    out.mkdir(parents=True, exist_ok=True)
    notes = []
    figures = (("history.png", lambda: ovm.plot_optimization_history(study)),
             ("importances.png", lambda: ovm.plot_param_importances(   # PED-ANOVA: no scikit-learn needed
                 study, evaluator=optuna.importance.PedAnovaImportanceEvaluator())),
             ("constraints.png", lambda: constraint_view(spec, study, out / "constraints.png")))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name, draw in figures if plots else ():
            try:
                drawn = draw()
                if drawn is not None:
                    _save(drawn, out / name)
            except Exception as exc:   # e.g. importances need 2+ complete trials: say so instead of failing
                notes.append(f"{name} not drawn: {exc}")
    best = best_trial(study)
    counts = {s.name: len(study.get_trials(deepcopy=False, states=(s,))) for s in TrialState}
    lines = [f"# Tuning study {study.study_name} ({spec.gait})", "", f"Storage: {location}", "",
             "Trials: " + ", ".join(f"{k.lower()} {v}" for k, v in counts.items() if v), ""]
    if best is None:
        lines += ["No complete trial yet."]
    else:
        if gait_plot:
            pool = SimPool(spec.profile)
            try:
                mapping = mapping_from_dict(spec.mapping_data(trial_params(spec, best)), spec.profile,
                                            source=spec.output_mapping)
                m = run_condition(spec, mapping, spec.conditions[0], pool, record_series=True)
                plot_gait(m, out / "best_gait.png")
            finally:
                pool.close()
        lines += [f"Best trial: {best.number}{'' if feasible(best) else ' (infeasible: closest to the constraints)'}",
                  "", *[f"- {line}" for line in provenance(spec, study, best, location)],
                  "- Constraints (<= 0 met): " + ", ".join(
                      f"{n} {c:+.3f}" for n, c in zip(constraint_names(spec), constraints_of(best))),
                  f"- Mapping written to: {mapping_path}" if mapping_path else "", "",
                  "| f Hz | A | mu | mass | seed | v m/s | lag err | roll rms deg | pitch rms deg | yaw deg | CoT |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in best.user_attrs.get("runs", []):
            lines.append(f"| {r['frequency_hz']:g} | {r['amplitude']:g} | {r['friction']:g} | {r['mass_scale']:g} | "
                         f"{r['seed']} | {r['speed_mps']:+.3f} | {r['lag_error']:.3f} | {r['roll_rms_deg']:.2f} | "
                         f"{r['pitch_rms_deg']:.2f} | {r['heading_drift_deg']:+.1f} | "
                         f"{'-' if r['cost_of_transport'] is None else format(r['cost_of_transport'], '.2f')} |")
        (out / "best_trial.json").write_text(json.dumps(
            {"number": best.number, "value": best.value, "params": best.params, "feasible": feasible(best),
             "constraints": constraints_of(best), "user_attrs": best.user_attrs}, indent=2), encoding="utf-8")
    if plots:
        lines += ["", "Plots: history.png, constraints.png, importances.png, best_gait.png", *notes]
    lines.append("")
    (out / "summary.md").write_text("\n".join(lines), encoding="utf-8")
    return notes
