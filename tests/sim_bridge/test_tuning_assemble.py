"""Frequency slices of a tuning study (tune_gait --frequency) and assemble_mapping, which joins the slices' best
trials into frequency schedules: real Optuna journal files, no simulation."""
import math
from pathlib import Path

import optuna
import pytest
import yaml

from cpg_core import CpgConfigError, load_mapping, load_robot_profile
from sim_bridge.tuning.assemble import main as assemble_main
from sim_bridge.tuning.space import tuning_spec_from_dict
from sim_bridge.tuning.study import JOURNAL_NAME, open_storage

TINY = Path(__file__).parent / "fixtures" / "tuning_tiny.yaml"
PROFILE = load_robot_profile("aibo_ers7")
KNOTS = [1.8, 2.2]


def _raw(scheduled_centre=True):
    data = yaml.safe_load(TINY.read_text())
    data["conditions"]["frequency_hz"] = KNOTS
    if scheduled_centre:
        data["parameters"][1]["knots"] = {"frequency_hz": KNOTS}
    return data


def _spec_file(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(_raw()))
    return path


def test_a_slice_keeps_one_frequency_and_one_knot_per_schedule():
    spec = tuning_spec_from_dict(_raw(), source="tiny.yaml", default_study="tiny")
    sliced = spec.at_frequency(2.2)
    assert sliced.study == "tiny_f2.2" and {c.frequency_hz for c in sliced.conditions} == {2.2}
    assert len(sliced.conditions) == len(spec.conditions) // 2
    assert [n for p in sliced.parameters for n in p.optuna_names()] == ["hind_knee_lead@f2.2", "hind_knee_centre@f2.2"]
    assert sliced.fingerprint() not in (spec.fingerprint(), spec.at_frequency(1.8).fingerprint())
    with pytest.raises(CpgConfigError) as exc:
        spec.at_frequency(2.0)
    assert exc.value.parameter == "--frequency" and "[1.8, 2.2]" in exc.value.allowed
    scalar = tuning_spec_from_dict(_raw(scheduled_centre=False), source="tiny.yaml")
    with pytest.raises(CpgConfigError) as exc:
        scalar.at_frequency(1.8)
    assert "hind_knee_centre" in exc.value.parameter and "frequency knots" in exc.value.allowed


def test_a_midpoint_slice_holds_the_other_knots_and_runs_halfway_to_them_too():
    spec = tuning_spec_from_dict(_raw(), source="tiny.yaml", default_study="tiny")
    sliced = spec.at_frequency(2.2, midpoints=True)
    assert sliced.study == "tiny_f2.2_mid"
    assert sorted({c.frequency_hz for c in sliced.conditions}) == [pytest.approx(2.0), 2.2]
    assert len(sliced.conditions) == len(spec.conditions)          # the slice's conditions at both frequencies
    assert [n for p in sliced.parameters for n in p.optuna_names()] == ["hind_knee_lead@f2.2", "hind_knee_centre@f2.2"]
    assert sliced.fingerprint() not in (spec.fingerprint(), spec.at_frequency(2.2).fingerprint())
    # the trial's mapping is the whole schedule: the 1.8 Hz knot at the base mapping's value, the 2.2 Hz one searched
    base = spec.base_params()
    data = sliced.mapping_data({"hind_knee_lead@f2.2": 0.05, "hind_knee_centre@f2.2": 70.0})
    rh = data["gaits"]["trot"]["legs"]["RH"]
    assert rh["j3"]["lead_cycles"] == {"frequency_hz": KNOTS, "values": [base["hind_knee_lead@f1.8"], 0.05]}
    assert rh["j3"]["centre_deg"]["values"] == [base["hind_knee_centre@f1.8"], 70.0]
    assert set(sliced.base_params()) == {"hind_knee_lead@f2.2", "hind_knee_centre@f2.2"}
    # an inner knot gets both neighbours' midpoints
    three = _raw()
    three["conditions"]["frequency_hz"] = [1.8, 2.2, 2.6]
    for p in three["parameters"]:
        p["knots"] = {"frequency_hz": [1.8, 2.2, 2.6]}
    inner = tuning_spec_from_dict(three, source="tiny.yaml").at_frequency(2.2, midpoints=True)
    assert sorted({c.frequency_hz for c in inner.conditions}) == pytest.approx([2.0, 2.2, 2.4])


def _add(study, params, value, constraints):
    dists = {n: optuna.distributions.FloatDistribution(0.0, 100.0) for n in params}
    study.add_trial(optuna.trial.create_trial(params=params, distributions=dists, value=value,
                                              user_attrs={"constraints": constraints, "lag_error_worst": 0.03,
                                                          "roll_pitch_rms_worst_deg": 2.0}))


def test_assemble_writes_each_slices_best_feasible_trial_at_its_knot(tmp_path):
    spec_file = _spec_file(tmp_path)
    spec = tuning_spec_from_dict(_raw(), source="tiny.yaml", default_study="tiny")
    reports = tmp_path / "reports"
    sliced = spec.at_frequency(1.8)
    study = optuna.create_study(study_name=sliced.study, direction="maximize",
                                storage=open_storage(str(reports / sliced.study / JOURNAL_NAME)))
    _add(study, {"hind_knee_lead@f1.8": 0.09, "hind_knee_centre@f1.8": 74.0}, 0.40, [0.0, 0.5, -1.0])  # infeasible
    _add(study, {"hind_knee_lead@f1.8": 0.02, "hind_knee_centre@f1.8": 66.0}, 0.20, [0.0, -0.2, -1.0])  # best
    _add(study, {"hind_knee_lead@f1.8": 0.07, "hind_knee_centre@f1.8": 68.0}, 0.10, [0.0, -0.2, -1.0])
    out = tmp_path / "config" / "mapping_tiny_joined.yaml"
    assert assemble_main([str(spec_file), "--base", "sim_tuned", "--output", str(out), "--reports", str(reports)]) == 0
    text = out.read_text()
    assert "tiny_f1.8: trial 1 of 3 (feasible)" in text and "trot at 2.2 Hz: no study" in text
    rh = yaml.safe_load(text)["gaits"]["trot"]["legs"]["RH"]["j3"]
    base = load_mapping("sim_tuned", PROFILE).for_gait("trot").at(2.2, 1.0)       # the 2.2 Hz knot: unchanged
    k = PROFILE.index(PROFILE.joint("RH", "j3").name)
    assert rh["lead_cycles"] == {"frequency_hz": KNOTS, "values": [0.02, pytest.approx(base.lead_cycles[k])]}
    assert rh["centre_deg"]["values"] == [66.0, pytest.approx(math.degrees(base.centre[k]))]
    # loadable, and interpolated between the knots
    joined = load_mapping(str(out), PROFILE).for_gait("trot")
    mid = joined.at(2.0, 1.0).lead_cycles[k]
    assert mid == pytest.approx(0.5 * (0.02 + base.lead_cycles[k]))
    # another trial of a slice on request; a bad request names the option
    assert assemble_main([str(spec_file), "--base", "sim_tuned", "--output", str(out), "--reports", str(reports),
                          "--trial", "tiny_f1.8=2"]) == 0
    assert yaml.safe_load(out.read_text())["gaits"]["trot"]["legs"]["RH"]["j3"]["lead_cycles"]["values"][0] == 0.07
    assert assemble_main([str(spec_file), "--base", "sim_tuned", "--output", str(out), "--trial", "tiny_f1.8"]) == 2
