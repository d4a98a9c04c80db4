"""ERS-7 leg kinematics: FK(IK(p)) == p over the workspace, joint senses as the profile documents, clear errors."""
import math

import numpy as np
import pytest

from cpg_core.errors import CpgConfigError
from cpg_core.kinematics import (UnreachableTargetError, forward_kinematics, inverse_kinematics,
                                 load_leg_geometries)

LEGS = ("LF", "RF", "RH", "LH")


@pytest.fixture(scope="module")
def geoms():
    return load_leg_geometries()


def _workspace_angles(geom, n, seed):
    """Joint angles inside the limits, on the IK's branch (bent knee, foot below the J2 axis)."""
    rng = np.random.default_rng(seed)
    lo, hi = np.array(geom.lower), np.array(geom.upper)
    lo[2] = geom.straight_knee + 1e-3
    hi[1] = math.radians(80.0)
    return rng.uniform(lo, hi, size=(n, 3))


@pytest.mark.parametrize("leg", LEGS)
def test_ik_inverts_fk_over_the_workspace(geoms, leg):
    geom = geoms[leg]
    q = _workspace_angles(geom, 5000, seed=LEGS.index(leg))
    p = forward_kinematics(geom, q)
    q_back = inverse_kinematics(geom, p)
    np.testing.assert_allclose(forward_kinematics(geom, q_back), p, atol=1e-12)
    np.testing.assert_allclose(q_back, q, atol=1e-6)


def test_geometry_matches_the_reference_numbers(geoms):
    lf, lh = geoms["LF"], geoms["LH"]
    # Zero pose: the foot hangs below the hip, straight-leg drop = thigh + shank * cos(shank angle).
    p = forward_kinematics(lf, np.zeros(3), frame="leg")
    assert p[2] == pytest.approx(-(0.0695 + 0.0654 * math.cos(math.radians(4.41))), abs=1e-9)
    assert p[1] == pytest.approx(0.0047)
    assert forward_kinematics(lh, np.zeros(3), frame="leg")[2] == pytest.approx(
        -(0.0695 + 0.0676 * math.cos(math.radians(11.54))), abs=1e-9)
    assert np.allclose([g.hip for g in geoms.values()],
                       [(0.065, 0.0625, 0), (0.065, -0.0625, 0), (-0.065, -0.0625, 0), (-0.065, 0.0625, 0)])


@pytest.mark.parametrize("leg", LEGS)
def test_joint_senses_follow_the_profile(geoms, leg):
    geom = geoms[leg]
    front = leg in ("LF", "RF")
    left = leg in ("LF", "LH")
    base = np.array([0.0, 0.2, 0.8])
    p0 = forward_kinematics(geom, base)
    d = 0.05
    dx1 = forward_kinematics(geom, base + [d, 0, 0])[0] - p0[0]
    dy2 = forward_kinematics(geom, base + [0, d, 0])[1] - p0[1]
    dx3 = forward_kinematics(geom, base + [0, 0, d])[0] - p0[0]
    assert (dx1 > 0) == front           # J1 positive: front leg forward, hind leg backward
    assert (dy2 > 0) == left            # J2 positive: outward (left legs +y, right legs -y)
    assert (dx3 > 0) == front           # knee bend: front foot forward (elbow back), hind foot backward


def test_unreachable_points_raise_named_errors(geoms):
    lf = geoms["LF"]
    far = np.array(lf.hip) + [0.0, 0.0, -0.2]
    with pytest.raises(UnreachableTargetError,
                       match=r"LF foot position.*hip-to-foot distance in \[0\.00\d+, 0\.13\d+\] m"):
        inverse_kinematics(lf, far)
    near = np.array(lf.hip) + [0.0, 0.0, -0.001]
    with pytest.raises(UnreachableTargetError, match="LF foot position"):
        inverse_kinematics(lf, near)
    # Reachable in space but only with a joint beyond its limit: the knee must bend more than 127 deg.
    folded = forward_kinematics(lf, [0.0, 0.2, math.radians(140)], frame="leg")
    with pytest.raises(UnreachableTargetError, match="joint limits"):
        inverse_kinematics(lf, folded, frame="leg")
    assert np.all(np.isfinite(inverse_kinematics(lf, folded, frame="leg", check_limits=False)))
    # A batch names the first bad sample and how many there are.
    batch = np.array([np.array(lf.hip) + [0.02, 0.01, -0.11]] * 3 + [far] * 2)
    with pytest.raises(UnreachableTargetError, match=r"sample 3 .*\(2 samples in all\)"):
        inverse_kinematics(lf, batch)


def test_bad_input_is_rejected(geoms):
    lf = geoms["LF"]
    with pytest.raises(CpgConfigError, match="foot positions"):
        inverse_kinematics(lf, [np.nan, 0.0, -0.1])
    with pytest.raises(CpgConfigError, match="shape"):
        inverse_kinematics(lf, [0.0, -0.1])
    with pytest.raises(CpgConfigError, match="frame"):
        forward_kinematics(lf, np.zeros(3), frame="world")
    with pytest.raises(CpgConfigError, match="thigh.length"):
        load_leg_geometries({"hip_offset": {"x": 0.065, "y": 0.0625}, "thigh": {"length": -1},
                             "shank": {"front": {"length": 0.06, "angle_deg": 0}}})
