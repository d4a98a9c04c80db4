"""tune_gait with real Optuna and real PyBullet on a tiny study: the search-space file, workers sharing a journal
file, resume after Ctrl-C, the mapping YAML it writes (loadable by name), the report folder."""
import copy
import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import optuna
import pytest
import yaml
from support.processes import executable_path, ros_env

from cpg_core import CpgConfigError, LocomotionController, load_mapping, load_robot_profile
from cpg_core.foot_path import FIELDS as FOOT_FIELDS
from cpg_core.mapping import mapping_from_dict
from sim_bridge.tuning.output import write_mapping_file
from sim_bridge.tuning.space import find_tuning_file, load_tuning_spec, tuning_spec_from_dict
from sim_bridge.tuning.study import FINISHED, JOURNAL_NAME, open_storage

pytestmark = pytest.mark.sim

TINY = Path(__file__).parent / "fixtures" / "tuning_tiny.yaml"
PROFILE = load_robot_profile("aibo_ers7")


def tune_gait(*args, **kw):
    return subprocess.run([str(executable_path("sim_bridge", "tune_gait")), *map(str, args), "--no-progress"],
                          capture_output=True, text=True, env=ros_env(), **kw)


def study_trials(location, name="tiny"):
    return optuna.load_study(study_name=name, storage=open_storage(str(location))).get_trials(deepcopy=False)


def _raw():
    return yaml.safe_load(TINY.read_text())


def _set(data, path, value):
    node = data
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node[k]
    if value is KeyError:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value


@pytest.mark.parametrize("path,value,key,allowed", [
    ("parameters.0.paths", ["gaits.trot.legs.XX.j3.lead_cycles"], "parameters[0].paths[0]", "leg in"),
    ("parameters.0.paths", ["gaits.trot.legs.RH.j1.polarity"], "parameters[0].paths[0]", "field in"),
    ("parameters.0.paths", ["gaits.walk.legs.RH.j3.lead_cycles"], "parameters[0].paths[0]", "tuned gait"),
    ("parameters.0.high", -0.5, "parameters[0].high", "> low"),
    ("parameters.0.bound", 1.0, "parameters[0].bound", "one of the keys"),
    ("parameters.0.knots", {"frequency_hz": [2.2, 1.8]}, "parameters[0].knots.frequency_hz", "increasing"),
    ("conditions.duration_s", KeyError, "conditions.duration_s", "required"),
    ("conditions.mass_scale", [0.0], "conditions.mass_scale", "within [0.1, 10.0]"),
    ("conditions.friction", "0.9", "conditions.friction", "a non-empty list"),
    ("gait", "gallop", "gait", "one of"),
    ("objective.max_lag", 0.1, "objective.max_lag", "one of the keys"),
    ("objective.min_foot_duty_factor", 1.5, "objective.min_foot_duty_factor", "within [0.0, 1.0]"),
])
def test_bad_search_space_is_rejected_naming_the_key(path, value, key, allowed):
    data = _raw()
    _set(data, path, value)
    with pytest.raises(CpgConfigError) as exc:
        tuning_spec_from_dict(data, source="tiny.yaml")
    assert exc.value.parameter.startswith("tiny.yaml.") and key in exc.value.parameter, str(exc.value)
    assert allowed in exc.value.allowed, str(exc.value)


def test_a_path_the_mapping_rejects_is_reported_with_the_mapping_key():
    data = _raw()
    data["parameters"][1] = {"name": "knee_gain", "path": "gaits.trot.legs.RH.j3.gain_deg", "low": 0.0, "high": 5.0}
    data["parameters"].append({"name": "lf_lead", "path": "legs.LF.j2.lead_cycles", "low": -0.9, "high": 0.9})
    tuning_spec_from_dict(data, source="tiny.yaml")          # valid
    data["parameters"][2]["path"] = "legs.LF.j1.lead_cycles"   # J1 is its leg's reference
    with pytest.raises(CpgConfigError) as exc:
        tuning_spec_from_dict(data, source="tiny.yaml")
    assert "parameters[2].paths" in exc.value.parameter and "j1" in exc.value.allowed


def test_command_rejects_a_bad_file_with_exit_2_and_the_key(tmp_path):
    data = _raw()
    data["conditions"]["frequency_hz"] = [9.0]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    out = tune_gait(bad, "--trials", "1", "--report", tmp_path / "r", timeout=60)
    assert out.returncode == 2, out.stderr
    assert "bad.yaml.conditions.frequency_hz[0] = 9.0" in out.stderr and "within [0.1, 5.0]" in out.stderr
    assert not (tmp_path / "r").exists() or not any((tmp_path / "r").iterdir())


def test_schedule_parameters_write_schedules_into_the_mapping():
    spec = load_tuning_spec(TINY)
    params = {"hind_knee_lead@f1.8": 0.02, "hind_knee_lead@f2.2": 0.08, "hind_knee_centre": 70.0}
    data = spec.mapping_data(params)
    rh = data["gaits"]["trot"]["legs"]["RH"]["j3"]
    assert rh["lead_cycles"] == {"frequency_hz": [1.8, 2.2], "values": [0.02, 0.08]} and rh["centre_deg"] == 70.0
    assert data["gaits"]["trot"]["legs"]["LH"]["j3"] == rh
    base = spec.base_params()       # trial 0: the base mapping's own values (sim_tuned: lead 0.05, centre 70)
    assert base == pytest.approx({"hind_knee_lead@f1.8": 0.05, "hind_knee_lead@f2.2": 0.05, "hind_knee_centre": 70.0})
    assert spec.base_mapping_data == copy.deepcopy(spec.base_mapping_data)   # untouched by mapping_data


def test_two_workers_share_one_journal_file_and_write_a_loadable_mapping(tmp_path, monkeypatch):
    report, out_dir = tmp_path / "report", tmp_path / "config"
    out = tune_gait(TINY, "--trials", 4, "--workers", 2, "--report", report,
                    "--output", out_dir / "mapping_tiny_tuned.yaml", timeout=240)
    assert out.returncode == 0, out.stdout + out.stderr
    trials = study_trials(report / JOURNAL_NAME)
    finished = [t for t in trials if t.state in FINISHED]
    assert len(finished) == 4 and len(trials) == 4, [t.state for t in trials]   # exactly: one ask lock
    assert len({t.user_attrs["worker"] for t in finished}) == 2      # both processes ran trials
    assert sorted(t.number for t in trials) == list(range(4))
    assert trials[0].user_attrs.get("origin") == "base mapping sim_tuned"
    # the mapping: loadable by name from a config folder, with its provenance in the header
    text = (out_dir / "mapping_tiny_tuned.yaml").read_text()
    assert "Study 'tiny'" in text and "trial " in text and "Objective: worst forward speed" in text
    assert "Conditions (2 runs of 1.5 s" in text and "mass_scale [0.9, 1.1]" in text
    monkeypatch.setenv("CPG_CONFIG_DIR", str(out_dir))
    m = load_mapping("tiny_tuned", PROFILE)
    assert m.name == "tiny_tuned" and m.for_gait("trot").lead_scheduled
    LocomotionController(mapping="tiny_tuned", gait="trot").step(0.01)
    for name in ("summary.md", "best_trial.json", "history.png", "constraints.png", "importances.png",
                 "best_gait.png"):
        assert (report / name).stat().st_size > 0, name


def test_ctrl_c_stops_cleanly_and_the_same_command_continues_the_study(tmp_path):
    report = tmp_path / "report"
    cmd = [str(executable_path("sim_bridge", "tune_gait")), str(TINY), "--trials", "3", "--report", str(report),
           "--output", str(tmp_path / "mapping_tiny_tuned.yaml"), "--no-progress", "--no-plots"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ros_env(),
                            start_new_session=True)
    journal = report / JOURNAL_NAME
    deadline = time.monotonic() + 120
    done = 0
    while time.monotonic() < deadline and proc.poll() is None:   # interrupt once the first trial is in
        try:
            done = sum(t.state in FINISHED for t in study_trials(journal))
        except KeyError:                                         # the study is not created yet
            done = 0
        if done >= 1:
            break
        time.sleep(0.2)
    assert proc.poll() is None and done >= 1, "the study did not start"
    os.killpg(proc.pid, signal.SIGINT)                         # Ctrl-C in a terminal: the whole process group
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stdout + stderr
    assert "rerun the same command" in stderr and "Traceback" not in stderr, stderr
    first = study_trials(journal)
    assert not [t for t in first if t.state == optuna.trial.TrialState.RUNNING]   # nothing left half-done
    n_first = sum(t.state in FINISHED for t in first)
    assert 1 <= n_first < 3
    assert (tmp_path / "mapping_tiny_tuned.yaml").exists()      # the best so far is written on the way out
    again = subprocess.run(cmd, capture_output=True, text=True, env=ros_env(), timeout=240)
    assert again.returncode == 0, again.stdout + again.stderr
    assert f"{n_first} finished trial(s)" in again.stdout
    trials = study_trials(journal)
    assert sum(t.state in FINISHED for t in trials) == 3
    assert {t.number for t in first} <= {t.number for t in trials}          # the old trials are kept
    assert max(t.number for t in trials) == len(trials) - 1 >= 2              # numbering continues


def test_a_rerun_with_another_search_space_is_refused(tmp_path):
    report = tmp_path / "report"
    spec = load_tuning_spec(TINY)
    from sim_bridge.tuning.study import create_or_load
    create_or_load(spec, str(report / JOURNAL_NAME))
    data = _raw()
    data["parameters"][1]["high"] = 80.0
    other = tmp_path / "tiny.yaml"
    other.write_text(yaml.safe_dump(data))
    out = tune_gait(other, "--trials", "1", "--report", report, timeout=60)
    assert out.returncode == 2 and "another search space" in out.stderr, out.stderr


def test_a_foot_path_study_writes_loci_fields_and_starts_from_the_base_loci(tmp_path):
    spec = load_tuning_spec("trot_feet")
    base = spec.base_params()       # trial 0: mapping_sim_feet.yaml's own values, at each frequency knot
    shipped = load_mapping("sim_feet", PROFILE).for_gait("trot").foot_path
    rh, lf = PROFILE.legs.index("RH"), PROFILE.legs.index("LF")
    stance, neutral, step_height, duty = (FOOT_FIELDS.index(f) for f in
                                          ("stance_height_m", "neutral_x_m", "step_height_m", "duty_factor"))
    for f in (1.5, 2.0, 2.5):
        values = shipped.at(f, 1.0).values
        assert base[f"hind_stance_height@f{f:g}"] == pytest.approx(values[stance, rh], abs=1e-9)
        assert base[f"front_neutral_x@f{f:g}"] == pytest.approx(values[neutral, lf], abs=1e-9)
    data = spec.mapping_data({**base, "hind_step_height@f2": 0.04, "duty_factor@f2": 0.55})
    path = data["gaits"]["trot"]["foot_path"]
    assert path["hind"]["step_height_m"]["values"][1] == 0.04 and path["duty_factor"]["values"][1] == 0.55
    loaded = load_mapping_from(data)
    values = loaded.for_gait("trot").foot_path.at(2.0, 1.0).values
    assert values[step_height, rh] == pytest.approx(0.04) and values[duty, lf] == pytest.approx(0.55)
    written = write_mapping_file(data, ["test"], tmp_path / "mapping_feet.yaml", PROFILE)   # the tuner's output
    again = load_mapping(str(written), PROFILE).for_gait("trot").foot_path.values
    np.testing.assert_array_equal(again, values)
    bad = _raw_feet()
    bad["parameters"][0]["path"] = "gaits.trot.foot_path.middle.duty_factor"
    with pytest.raises(CpgConfigError) as exc:
        tuning_spec_from_dict(bad, source="feet.yaml")
    assert "parameters[0].paths[0]" in exc.value.parameter and "foot_path" in exc.value.allowed


def load_mapping_from(data):
    return mapping_from_dict(data, PROFILE)


def _raw_feet():
    return yaml.safe_load(find_tuning_file("trot_feet").read_text())


def test_a_second_command_on_the_same_journal_is_refused_and_the_first_goes_on(tmp_path):
    """A local journal serves one command (its --workers share it): a second tune_gait on the same report folder
    must not mark the first one's running trials failed (which crashed it), but refuse with the reason."""
    report = tmp_path / "report"
    cmd = [str(executable_path("sim_bridge", "tune_gait")), str(TINY), "--trials", "2", "--report", str(report),
           "--output", str(tmp_path / "mapping_tiny_tuned.yaml"), "--no-progress", "--no-plots"]
    first = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ros_env())
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and first.poll() is None and not (report / "tune_gait.lock").exists():
        time.sleep(0.1)
    assert first.poll() is None, "the first command ended before the second could start"
    second = subprocess.run(cmd, capture_output=True, text=True, env=ros_env(), timeout=60)
    assert second.returncode == 2, second.stdout + second.stderr
    assert "no other tune_gait is running" in second.stderr and str(first.pid) in second.stderr, second.stderr
    stdout, stderr = first.communicate(timeout=240)
    assert first.returncode == 0 and "Traceback" not in stderr, stdout + stderr
    trials = study_trials(report / JOURNAL_NAME)
    assert sum(t.state in FINISHED for t in trials) == 2
    assert not [t for t in trials if t.state == optuna.trial.TrialState.FAIL]
    again = subprocess.run(cmd, capture_output=True, text=True, env=ros_env(), timeout=120)   # lock released
    assert again.returncode == 0 and "2 finished trial(s)" in again.stdout, again.stdout + again.stderr


def test_the_foot_duty_floor_is_a_constraint_on_the_least_loaded_foot():
    """A trot carried by its hind pair (front feet down 1 % of the time) is infeasible under
    min_foot_duty_factor, and only that constraint says so."""
    from sim_bridge.tuning.evaluate import Evaluation, constraint_names
    raw = _raw()
    raw["objective"] = {"min_foot_duty_factor": 0.1}
    spec = tuning_spec_from_dict(raw, "tiny.yaml")
    ev = Evaluation(speed_worst_mps=0.9, lag_error_worst=0.01, roll_pitch_rms_worst_deg=1.0, falls=0,
                    speed_drop_worst_mps=0.0, cost_of_transport_mean=1.0, heading_drift_worst_deg=1.0,
                    duty_mean_worst=0.25, duty_foot_worst=0.01)
    names, c = constraint_names(spec), ev.constraints(spec)
    assert len(names) == len(c) and "foot" in names[-1]
    assert c[-1] == pytest.approx((0.1 - 0.01) / 0.05) and all(v <= 0 for v in c[:-1])
    ev.duty_foot_worst = 0.3
    assert ev.constraints(spec)[-1] < 0


@pytest.mark.parametrize("path", sorted((Path(__file__).parents[2] / "config" / "tuning").glob("*.yaml")),
                         ids=lambda p: p.stem)
def test_every_shipped_tuning_file_loads(path):
    spec = load_tuning_spec(path)
    assert spec.parameters and spec.conditions
