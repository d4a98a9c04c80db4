"""Trajectory-based reference gait: locus through its nodes, Fourier analysis, automatic CPG mapping."""
import dataclasses
import math

import numpy as np
import pytest

from cpg_core.errors import CpgConfigError
from cpg_core.kinematics import UnreachableTargetError, forward_kinematics, load_leg_geometries
from cpg_tools.reference import (JointTrajectories, amplitude_spectrum, derive_cpg_mapping, foot_locus,
                                fourier_series, joint_trajectories, lagrange_interpolate, load_reference_gait,
                                parse_reference_gait, swing_nodes, to_body_frame, uniform_phase)
from cpg_core.config import load_yaml


@pytest.fixture(scope="module")
def ref():
    return load_reference_gait()


@pytest.fixture(scope="module")
def geoms():
    return load_leg_geometries()


def test_lagrange_passes_its_nodes_and_is_exact_for_a_parabola():
    t = [0.0, 0.4, 1.0]
    y = np.array([[1.0, 2.0], [3.0, -1.0], [0.5, 0.0]])
    np.testing.assert_allclose(lagrange_interpolate(t, y, np.array(t)), y, atol=1e-15)
    s = np.linspace(-1, 2, 7)
    par = 2 * s ** 2 - 3 * s + 1
    nodes = np.array([0, 1, 3.0])
    np.testing.assert_allclose(lagrange_interpolate(nodes, 2 * nodes ** 2 - 3 * nodes + 1, s), par, atol=1e-12)
    with pytest.raises(CpgConfigError, match="distinct"):
        lagrange_interpolate([0, 0, 1], [1, 2, 3], s)


def test_locus_passes_its_nodes_and_stance_is_a_ground_line(ref):
    locus, duty = ref.front, ref.duty_factor
    lift_off, apex, touch_down = swing_nodes(locus)
    got = foot_locus(locus, duty, np.array([0.0, duty, duty + (1 - duty) / 2, 1.0 - 1e-12]))
    np.testing.assert_allclose(got[0], touch_down, atol=1e-12)
    np.testing.assert_allclose(got[1], lift_off, atol=1e-12)
    np.testing.assert_allclose(got[2], apex, atol=1e-12)
    np.testing.assert_allclose(got[3], touch_down, atol=1e-9)
    assert apex[2] - lift_off[2] == pytest.approx(locus.step_height)
    assert touch_down[0] - lift_off[0] == pytest.approx(locus.step_length)
    ph = uniform_phase(400)
    feet = foot_locus(locus, duty, ph)
    stance = feet[ph < duty]
    np.testing.assert_allclose(stance[:, 2], -locus.stance_height)   # flat
    assert np.all(np.diff(stance[:, 0]) < 0)                           # sliding backward, uniformly
    np.testing.assert_allclose(np.diff(stance[:, 0], 2), 0, atol=1e-12)
    swing = feet[ph >= duty]
    assert np.all(swing[:, 2] >= -locus.stance_height - 1e-12) and swing[:, 2].max() <= apex[2] + 1e-12


def test_reference_joint_trajectories_reproduce_the_locus(ref, geoms):
    traj = joint_trajectories(ref, geoms)
    for leg, geom in geoms.items():
        np.testing.assert_allclose(forward_kinematics(geom, traj.angles[leg]),
                                   to_body_frame(geom, traj.feet[leg]), atol=1e-12)
    # Left/right mirror images: the same joint angles.
    np.testing.assert_allclose(traj.angles["LF"], traj.angles["RF"], atol=1e-12)
    np.testing.assert_allclose(traj.angles["LH"], traj.angles["RH"], atol=1e-12)


def test_fourier_series_recovers_amplitudes_and_phases():
    ph = uniform_phase(256)
    x = 3.0 + 2.0 * np.sin(2 * np.pi * ph + 0.7) + 0.5 * np.sin(2 * np.pi * 2 * ph - 1.2) + 0.1 * np.sin(
        2 * np.pi * 5 * ph + 3.0)
    s = fourier_series(x)
    assert s.mean == pytest.approx(3.0)
    np.testing.assert_allclose(s.amplitude[[1, 2, 5]], [2.0, 0.5, 0.1], atol=1e-12)
    np.testing.assert_allclose(s.phase_rad[[1, 2, 5]], [0.7, 2 * np.pi - 1.2, 3.0], atol=1e-12)
    np.testing.assert_allclose(np.delete(s.amplitude, [1, 2, 5]), 0, atol=1e-12)
    np.testing.assert_allclose(s.evaluate(ph), x, atol=1e-12)
    # A record of whole periods: the spectrum peaks at the frequency with the sinusoid's amplitude.
    t = np.arange(400) / 100.0   # 4 s at 100 Hz
    f, a = amplitude_spectrum(1.0 + 2.0 * np.sin(2 * np.pi * 2.0 * t) + 0.3 * np.cos(2 * np.pi * 4.0 * t), 100.0)
    assert a[np.argmin(abs(f - 0.0))] == pytest.approx(1.0)
    assert a[np.argmin(abs(f - 2.0))] == pytest.approx(2.0)
    assert a[np.argmin(abs(f - 4.0))] == pytest.approx(0.3)
    with pytest.raises(CpgConfigError, match="periodic samples"):
        fourier_series(np.array([1.0, np.nan, 2.0, 3.0]))


def _synthetic(centre, gain, lead, hind_delay=0.0, n=128):
    """Pure-sine trajectories: front legs as given, hind J1 mirrored (anti-phase) and otherwise the same."""
    ph = uniform_phase(n)
    angles = {}
    for leg in ("LF", "RF", "RH", "LH"):
        hind = leg in ("RH", "LH")
        psi = 0.4 + (np.pi if hind else 0.0) + 2 * np.pi * (hind_delay if hind else 0.0)
        cols = []
        for k in range(3):
            base = psi - (np.pi if (hind and k > 0) else 0.0)
            cols.append(np.radians(centre[k] + gain[k] * np.sin(2 * np.pi * ph + base + 2 * np.pi * lead[k])))
        angles[leg] = np.stack(cols, axis=1)
    return JointTrajectories(2.0, ph, angles)


def test_derive_mapping_recovers_a_pure_sine_reference_exactly():
    centre, gain, lead = (-12.1358, 12.0754, 57.4698), (28.2629, 13.9287, 33.5249), (0.0, 0.25, 0.2)
    m = derive_cpg_mapping(_synthetic(centre, gain, lead))
    assert m.frequency_hz == 2.0
    for leg in ("LF", "RF", "RH", "LH"):
        for k, role in enumerate(("j1", "j2", "j3")):
            fit = m.fits[leg][role]
            assert fit.centre_deg == pytest.approx(centre[k], abs=1e-9)
            assert fit.gain_deg == pytest.approx(gain[k], abs=1e-9)
            assert fit.lead_cycles == pytest.approx(lead[k], abs=1e-9)
            assert fit.fit_error < 1e-12
        assert m.fits[leg]["j1"].polarity == (-1 if leg in ("RH", "LH") else 1)
        assert m.j1_timing_error_cycles[leg] == pytest.approx(0.0, abs=1e-12)
    d = m.mapping_dict("synthetic")
    assert d["joints"]["j2"] == {"centre_deg": 12.0754, "gain_deg": 13.9287, "lead_cycles": 0.25, "polarity": 1}
    assert d["legs"] == {"RH": {"j1": {"polarity": -1}}, "LH": {"j1": {"polarity": -1}}}


def test_derive_mapping_reports_hind_timing_error_and_fit_error():
    m = derive_cpg_mapping(_synthetic((0, 0, 0), (10, 5, 5), (0, 0.25, 0.25), hind_delay=0.03))
    assert m.j1_timing_error_cycles["LH"] == pytest.approx(0.03, abs=1e-12)
    assert m.fits["LH"]["j2"].lead_cycles == pytest.approx(0.25, abs=1e-12)
    # A square-ish wave is fitted worse than a sine; the error is the RMS residual over the range.
    ph = uniform_phase(256)
    sq = np.radians(np.where(ph < 0.5, 10.0, -10.0))[:, None] * np.ones(3)
    m2 = derive_cpg_mapping(JointTrajectories(1.0, ph, {"LF": sq}))
    # First harmonic of a +-1 square wave is 4/pi; residual RMS sqrt(1 - 8/pi^2), range 2.
    assert m2.fits["LF"]["j1"].gain_deg == pytest.approx(40 / np.pi, rel=1e-3)
    assert m2.fits["LF"]["j1"].fit_error == pytest.approx(math.sqrt(1 - 8 / np.pi ** 2) / 2, rel=1e-2)


def test_reference_mapping_is_committed_and_matches_a_fresh_derivation(ref, geoms):
    derived = derive_cpg_mapping(joint_trajectories(ref, geoms))
    committed = load_yaml("mapping_reference.yaml")
    fresh = derived.mapping_dict("reference")
    assert committed["joints"] == fresh["joints"]
    assert committed["profile"] == fresh["profile"] == "aibo_ers7"   # regenerating keeps the robot it is for
    assert committed.get("legs") == fresh.get("legs")
    assert committed["frequency_hz"] == pytest.approx(ref.frequency_hz)
    # The walk's knee and abductor lead the rotator (foot lifts during the forward swing).
    for role in ("j2", "j3"):
        assert 0.2 < derived.fits["LF"][role].lead_cycles < 0.5
    for leg, err in derived.j1_timing_error_cycles.items():
        assert abs(err) < 0.2, (leg, err)


def test_reference_mapping_loads_with_the_mapping_module():
    mapping = pytest.importorskip("cpg_core.mapping")
    from cpg_core.profile import load_robot_profile
    prof = mapping.load_mapping("mapping_reference.yaml", load_robot_profile())
    assert prof.frequency_hz == pytest.approx(load_reference_gait().frequency_hz)


def test_unreachable_locus_names_the_leg(ref, geoms):
    too_low = dataclasses.replace(ref, front=dataclasses.replace(ref.front, stance_height=0.19))
    with pytest.raises(UnreachableTargetError, match="(LF|RF) foot position"):
        joint_trajectories(too_low, geoms)


@pytest.mark.parametrize("key,value,match", [
    ("duty_factor", 1.2, "duty_factor"), ("frequency_hz", float("nan"), "frequency_hz"),
    ("samples_per_cycle", 3, "samples_per_cycle")])
def test_bad_reference_parameters_are_rejected(key, value, match):
    data = load_yaml("reference_gait.yaml")
    data[key] = value
    with pytest.raises(CpgConfigError, match=match):
        parse_reference_gait(data)


def test_unknown_locus_key_is_rejected():
    data = load_yaml("reference_gait.yaml")
    data["front"] = dict(data["front"], step_lenght_m=0.05)
    with pytest.raises(CpgConfigError, match="step_lenght_m"):
        parse_reference_gait(data)


def test_half_range_reading_reproduces_paper_eq4_from_the_reference(ref, geoms):
    """The reference locus was chosen so that its LF ranges are the paper's; read as the paper did (mid-range,
    half-range) it gives eq. (4) back; the first-harmonic gains are smaller (a non-sine's first term)."""
    traj = joint_trajectories(ref, geoms)
    paper = load_yaml("mapping_paper.yaml")["joints"]
    half = derive_cpg_mapping(traj, gain_method="half_range")
    first = derive_cpg_mapping(traj)
    for role in ("j1", "j2", "j3"):
        h, f, p = half.fits["LF"][role], first.fits["LF"][role], paper[role]
        assert h.centre_deg == pytest.approx(p["centre_deg"], abs=1.0), role
        assert h.gain_deg == pytest.approx(p["gain_deg"], abs=2.0), role
        assert h.range_deg[0] == pytest.approx(p["centre_deg"] - p["gain_deg"], abs=2.5), role
        assert h.range_deg[1] == pytest.approx(p["centre_deg"] + p["gain_deg"], abs=2.5), role
        assert f.gain_deg < h.gain_deg
        assert f.fit_error < 0.2
        assert f.lead_cycles == h.lead_cycles
    with pytest.raises(CpgConfigError, match="gain_method"):
        derive_cpg_mapping(traj, gain_method="peak")


def test_half_range_of_a_pure_sine_is_its_amplitude():
    m = derive_cpg_mapping(_synthetic((5.0, 10.0, 50.0), (20.0, 10.0, 30.0), (0.0, 0.25, 0.25), n=512),
                           gain_method="half_range")
    fit = m.fits["LF"]["j3"]
    assert fit.centre_deg == pytest.approx(50.0, abs=0.01)
    assert fit.gain_deg == pytest.approx(30.0, abs=0.01)
    assert m.mapping_dict()["description"].startswith("Derived from the reference gait (mid-range")
