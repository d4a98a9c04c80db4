"""Output mapping (paper eq. 4): ranges, polarity, clamping, velocities, per-gait overrides, any mapping file."""
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
import yaml

from cpg_core import CpgConfigError, LocomotionController, load_mapping, load_robot_profile, map_outputs

PROFILE = load_robot_profile("aibo_ers7")
PAPER_LF_RANGES_DEG = {"j1": (-40.3987, 16.1272), "j2": (-1.8532, 26.0041), "j3": (23.9449, 90.9948)}


def _trace(ctrl, seconds, dt=0.001):
    pos, vel = [], []
    for _ in range(int(round(seconds / dt))):
        t = ctrl.step(dt)
        pos.append(t.positions)
        vel.append(t.velocities)
    return np.array(pos), np.array(vel)


def test_lf_joints_span_the_paper_ranges_at_nominal_amplitude():
    ctrl = LocomotionController(gait="walk", limit_velocity=False)   # eq. (4) itself, before the slew limit
    # Over one whole cycle at 1 ms the sampled extremes are within (2 pi f dt)^2/2 * gain of the true ones;
    # the exact extremes follow from the mapping: centre +- gain.
    pos, _ = _trace(ctrl, 1.0, 0.0005)
    m = ctrl.mapping.for_gait("walk")
    for role, (lo, hi) in PAPER_LF_RANGES_DEG.items():
        k = PROFILE.index(PROFILE.joint("LF", role).name)
        c, g = math.degrees(m.centre[k]), math.degrees(m.gain[k])
        assert c - g == pytest.approx(lo, abs=1e-3) and c + g == pytest.approx(hi, abs=1e-3)
        span = np.degrees([pos[:, k].min(), pos[:, k].max()])
        assert span[0] == pytest.approx(lo, abs=2e-3) and span[1] == pytest.approx(hi, abs=2e-3)


def test_hind_j1_is_mirrored():
    m = load_mapping("paper", PROFILE).for_gait(None)
    for leg, sign in (("LF", 1), ("RF", 1), ("RH", -1), ("LH", -1)):
        k = PROFILE.index(PROFILE.joint(leg, "j1").name)
        assert m.polarity[k] == sign
    ctrl = LocomotionController(gait="trot")   # LF and RH in phase: their J1 commands move opposite ways
    pos, _ = _trace(ctrl, 0.5)
    lf, rh = PROFILE.index("lf_j1_rotator"), PROFILE.index("rh_j1_rotator")
    a, b = pos[:, lf] - pos[:, lf].mean(), pos[:, rh] - pos[:, rh].mean()
    assert np.corrcoef(a, b)[0, 1] < -0.999


def test_velocities_are_the_analytic_derivative():
    ctrl = LocomotionController(gait="walk", limit_velocity=False)   # the mapping's own derivative
    ctrl.set_amplitude(0.7)                      # r moving too: dr/dt term exercised
    pos, vel = _trace(ctrl, 0.3, 0.0005)
    fd = (pos[2:] - pos[:-2]) / 0.001
    assert np.max(np.abs(fd - vel[1:-1])) < 2e-3


def test_amplitude_scales_the_swing_around_a_fixed_centre():
    ctrl = LocomotionController(gait="walk", amplitude=0.5)
    pos, _ = _trace(ctrl, 1.0, 0.0005)
    m = ctrl.mapping.for_gait("walk")
    k = PROFILE.index("lf_j3_knee")
    assert pos[:, k].max() == pytest.approx(m.centre[k] + 0.5 * m.gain[k], abs=1e-4)
    assert pos[:, k].min() == pytest.approx(m.centre[k] - 0.5 * m.gain[k], abs=1e-4)


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


BASE = """
    name: test
    description: test mapping
    frequency_hz: 2.0
    joints:
      j1: {centre_deg: -12.0, gain_deg: 28.0, lead_cycles: 0.0, polarity: 1}
      j2: {centre_deg: 12.0, gain_deg: 14.0, lead_cycles: 0.25, polarity: 1}
      j3: {centre_deg: 57.0, gain_deg: 33.0, lead_cycles: 0.25, polarity: 1}
    legs:
      RH: {j1: {polarity: -1}}
      LH: {j1: {polarity: -1}}
"""


def test_any_mapping_file_by_name_and_per_gait_overrides_blend(tmp_path, monkeypatch):
    _write(tmp_path, "mapping_tuned.yaml", BASE + """
    gaits:
      trot:
        frequency_hz: 2.5
        joints: {j1: {centre_deg: -5.0}, j3: {lead_cycles: 0.2}}
        legs: {LF: {j2: {gain_deg: 10.0}}}
    """)
    monkeypatch.setenv("CPG_CONFIG_DIR", str(tmp_path))
    ctrl = LocomotionController(mapping="tuned", gait="walk")
    assert ctrl.frequency_hz == 2.0
    trot = ctrl.mapping.for_gait("trot")
    k_rh1, k_lf2 = PROFILE.index("rh_j1_rotator"), PROFILE.index("lf_j2_abductor")
    assert math.degrees(trot.centre[k_rh1]) == pytest.approx(-5.0) and trot.polarity[k_rh1] == -1
    assert math.degrees(trot.gain[k_lf2]) == pytest.approx(10.0)
    assert math.degrees(ctrl.mapping.for_gait("walk").gain[k_lf2]) == pytest.approx(14.0)
    prev = ctrl.step(0.002)
    ctrl.set_gait("trot")
    max_jump = 0.0
    for _ in range(500):
        cur = ctrl.step(0.002)
        max_jump = max(max_jump, float(np.max(np.abs(cur.positions - prev.positions))))
        prev = cur
    assert max_jump < 0.04                       # blended, not switched
    assert ctrl.frequency_hz == 2.5
    pos, _ = _trace(ctrl, 0.4, 0.0005)           # one 2.5 Hz cycle
    k = PROFILE.index("lf_j1_rotator")
    assert math.degrees(0.5 * (pos[:, k].max() + pos[:, k].min())) == pytest.approx(-5.0, abs=1e-2)
    assert math.degrees(0.5 * (pos[:, k_lf2].max() - pos[:, k_lf2].min())) == pytest.approx(10.0, abs=1e-2)
    # the knee's lead over J1 is now 0.2 cycles: theta_knee - theta_j1 = 2 pi 0.2
    th = ctrl.state().phases
    lead = (th[PROFILE.index("lf_j3_knee")] - th[k]) % (2 * math.pi) / (2 * math.pi)
    assert lead == pytest.approx(0.2, abs=0.01)


def test_clamping_to_the_profile_limits_is_counted(tmp_path):
    path = _write(tmp_path, "mapping_wide.yaml", BASE.replace("gain_deg: 33.0", "gain_deg: 80.0"))
    ctrl = LocomotionController(mapping=path)
    pos, _ = _trace(ctrl, 0.5)
    knees = [PROFILE.index(PROFILE.joint(leg, "j3").name) for leg in PROFILE.legs]
    assert ctrl.clamp_count > 0
    assert np.all(pos[:, knees] <= PROFILE.upper[knees] + 1e-12)
    assert np.all(pos[:, knees] >= PROFILE.lower[knees] - 1e-12)
    assert np.isclose(pos[:, knees].max(), PROFILE.upper[knees[0]])
    assert ctrl.clamp_count > 0 and LocomotionController().clamp_count == 0


@pytest.mark.parametrize("patch,parameter", [
    (("polarity: -1}}\n      LH", "polarity: 0}}\n      LH"), "polarity"),
    (("gain_deg: 14.0", "gain_deg: -14.0"), "gain_deg"),
    (("centre_deg: 57.0", "centre_deg: .nan"), "centre_deg"),
    (("frequency_hz: 2.0", "frequency_hz: -1"), "frequency_hz"),
    (("j1: {centre_deg: -12.0, gain_deg: 28.0, lead_cycles: 0.0",
      "j1: {centre_deg: -12.0, gain_deg: 28.0, lead_cycles: 0.1"), "lead_cycles"),
    (("RH: {j1", "XX: {j1"), "legs"),
    (("j2: {centre_deg: 12.0,", "j2: {centre: 12.0,"), "joints.j2"),
])
def test_bad_mapping_files_raise_naming_the_field(tmp_path, patch, parameter):
    text = BASE.replace(*patch)
    assert text != BASE
    path = _write(tmp_path, "mapping_bad.yaml", text)
    with pytest.raises(CpgConfigError) as exc:
        load_mapping(path, PROFILE)
    assert parameter in exc.value.parameter


def test_mapping_override_for_unknown_gait_is_rejected(tmp_path):
    path = _write(tmp_path, "mapping_x.yaml", BASE + "    gaits: {gallop: {frequency_hz: 3.0}}\n")
    with pytest.raises(CpgConfigError, match="gallop"):
        LocomotionController(mapping=path)


@pytest.mark.parametrize("name", ["paper", "sim_tuned", "sim_gaits", "reference"])
def test_the_ers7_mappings_are_refused_for_another_robot(name):
    """A1 with the ERS-7's angles would be a silent wrong motion: every ERS-7 mapping names its profile."""
    with pytest.raises(CpgConfigError) as exc:
        load_mapping(name, load_robot_profile("a1"))
    assert exc.value.parameter.endswith(".profile") and "'a1'" in exc.value.allowed
    assert load_mapping(name, PROFILE).name


def test_map_outputs_is_eq_4_centre_plus_signed_gain_times_the_output():
    resolved = load_mapping("paper", load_robot_profile("aibo_ers7")).for_gait("walk")
    s = np.linspace(-1.0, 1.0, 12)
    assert np.allclose(map_outputs(s, resolved), resolved.centre + resolved.polarity * resolved.gain * s)
    assert np.allclose(map_outputs(np.zeros(12), resolved), resolved.centre)
    assert np.any(resolved.polarity < 0) and np.any(resolved.gain > 0.1)   # both signs and real gains are exercised


@pytest.mark.parametrize("path", sorted((Path(__file__).parents[2] / "config").glob("mapping_*.yaml")),
                         ids=lambda p: p.stem)
def test_every_shipped_mapping_loads_for_its_robot(path):
    """Each config/mapping_*.yaml is a valid mapping for the profile it names (the ERS-7's if none), every gait."""
    data = yaml.safe_load(path.read_text())
    mapping = load_mapping(path.stem.removeprefix("mapping_"), load_robot_profile(data.get("profile", "aibo_ers7")))
    for gait in ("walk", "trot", "pace", "bound"):
        assert mapping.for_gait(gait).frequency_hz > 0
