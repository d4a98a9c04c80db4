"""Gait table loading and validation; footfall order and lags read back from the controller's output traces."""
import dataclasses
import math
import textwrap

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController, load_gait_table

GAITS = load_gait_table()
EXPECTED_ORDER = {"walk": ["LF", "RH", "RF", "LH"]}


def test_table_has_the_four_paper_gaits_in_leg_order():
    assert GAITS.legs == ("LF", "RF", "RH", "LH")
    assert GAITS.names == ("walk", "trot", "pace", "bound")
    assert GAITS["walk"].lags == (0.0, 0.5, 0.25, 0.75)
    # dphi_ij = 2 pi (lag_i - lag_j), antisymmetric
    d = GAITS["trot"].phase_offsets
    np.testing.assert_allclose(d, -d.T)
    assert d[1, 0] == pytest.approx(math.pi)
    for table, field, value in ((GAITS, "legs", ("RF",)), (GAITS["walk"], "lags", (0.0,) * 4)):
        with pytest.raises(dataclasses.FrozenInstanceError):   # a loaded table is shared: it cannot be changed
            setattr(table, field, value)


def _lags_from_outputs(ctrl, seconds):
    """Each leg's lag behind LF (cycles), from the phase of the J1 joint command's first Fourier term."""
    profile, dt = ctrl.profile, 0.002
    m = ctrl.mapping.for_gait(ctrl.gait)
    idx = {leg: profile.index(profile.joint(leg, "j1").name) for leg in profile.legs}
    t, traces = [], []
    for k in range(int(round(seconds / dt))):
        pos = ctrl.step(dt).positions
        t.append((k + 1) * dt)
        # undo the mapping's polarity and centre: the leg's own swing, forward positive for every leg
        traces.append([(pos[idx[leg]] - m.centre[idx[leg]]) / m.signed_gain[idx[leg]] for leg in profile.legs])
    t, x = np.array(t), np.array(traces)
    z = np.exp(-2j * math.pi * ctrl.frequency_hz * t) @ x        # first harmonic of each leg
    lag = np.mod(np.angle(z[0]) - np.angle(z), 2 * math.pi) / (2 * math.pi)
    return dict(zip(profile.legs, lag))


@pytest.mark.parametrize("gait", GAITS.names)
def test_footfall_lags_match_the_table(gait):
    ctrl = LocomotionController(gait=gait)
    lags = _lags_from_outputs(ctrl, 2.0)          # four whole 2 Hz cycles
    for leg in GAITS.legs:
        err = (lags[leg] - GAITS[gait].lag(leg) + 0.5) % 1.0 - 0.5
        assert abs(err) < 0.005, (gait, leg, lags[leg])
    if gait in EXPECTED_ORDER:
        order = sorted(GAITS.legs, key=lambda leg: lags[leg] if lags[leg] < 0.995 else 0.0)
        assert order == EXPECTED_ORDER[gait]


def test_walk_footfall_order_from_zero_crossings():
    ctrl = LocomotionController(gait="walk")
    profile, dt = ctrl.profile, 0.001
    m = ctrl.mapping.for_gait("walk")
    idx = {leg: profile.index(profile.joint(leg, "j1").name) for leg in profile.legs}
    prev = {leg: None for leg in idx}
    events = []
    for k in range(1500):
        pos = ctrl.step(dt).positions
        for leg, j in idx.items():
            x = (pos[j] - m.centre[j]) / m.signed_gain[j]     # forward swing, every leg alike
            if prev[leg] is not None and prev[leg] > 0.0 >= x:  # leg starts moving back from its front point
                events.append(leg)
            prev[leg] = x
    seq = events[:8]
    start = seq.index("LF")
    assert seq[start:start + 4] == ["LF", "RH", "RF", "LH"]


def _write(tmp_path, text):
    path = tmp_path / "gaits.yaml"
    path.write_text(textwrap.dedent(text))
    return path


GOOD = """
    gaits:
      walk: {lags: {LF: 0.0, RF: 0.5, RH: 0.25, LH: 0.75}}
      gallop: {description: rotary gallop, lags: {LF: 0.0, RF: 0.1, RH: 0.6, LH: 0.5}, duty_factor: 0.3}
"""


def test_adding_a_gait_is_a_yaml_edit(tmp_path):
    path = _write(tmp_path, GOOD)
    ctrl = LocomotionController(gaits=path, gait="walk")
    assert "gallop" in ctrl.gait_names
    ctrl.set_gait("gallop")
    for _ in range(200):
        ctrl.step(0.005)
    assert not ctrl.transition_in_progress
    lags = _lags_from_outputs(ctrl, 2.0)
    for leg, want in {"LF": 0.0, "RF": 0.1, "RH": 0.6, "LH": 0.5}.items():
        assert abs((lags[leg] - want + 0.5) % 1.0 - 0.5) < 0.005


@pytest.mark.parametrize("bad,parameter", [
    ("LH: 0.75}}", "LH: 1.25}}"),
    ("LH: 0.75}}", "LH: .nan}}"),
    ("LH: 0.75}}", "LH: -0.1}}"),
    ("RH: 0.25, LH: 0.75}}", "RH: 0.25}}"),
    ("duty_factor: 0.3", "duty_factor: 1.5"),
    ("duty_factor: 0.3", "duty_factor: 0.0"),     # both ends of (0, 1) are open
    ("duty_factor: 0.3", "duty_factor: 1.0"),
    ("LH: 0.75}}", "LH: 1.0}}"),                  # a lag of a whole cycle is 0: [0, 1)
    ("LH: 0.75}}", "LH: 0.75, XX: 0.5}}"),        # a leg the robot does not have
    ("walk: {lags", "walk: {lag"),
])
def test_bad_gait_tables_raise(tmp_path, bad, parameter):
    text = GOOD.replace(bad, parameter)
    assert text != GOOD
    with pytest.raises(CpgConfigError) as exc:
        load_gait_table(_write(tmp_path, text))
    assert "gaits" in exc.value.parameter


def test_unknown_gait_name_raises_with_the_allowed_names():
    with pytest.raises(CpgConfigError) as exc:
        GAITS.get("gallop")
    assert exc.value.value == "gallop" and "walk" in exc.value.allowed


def test_a_gait_name_must_be_an_identifier(tmp_path):
    with pytest.raises(CpgConfigError, match=r"gait name = 'slow walk'.*an identifier"):
        load_gait_table(_write(tmp_path, GOOD.replace("walk: {lags", "slow walk: {lags")))


def test_an_empty_gaits_section_is_refused():
    from cpg_core.gaits import gait_table_from_dict
    for data in ({"gaits": {}}, {"gaits": []}, {}):
        with pytest.raises(CpgConfigError, match=r"gaits.*a non-empty mapping"):
            gait_table_from_dict(data)
