"""Abduction-first leg kinematics (Unitree A1, MIT Mini Cheetah): FK(IK(p)) == p, the URDFs' joint senses, the
knee branch, points out of reach flagged, bad geometry files rejected naming the key."""
import numpy as np
import pytest

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError
from cpg_core.kinematics import (
    LegChains,
    UnreachableTargetError,
    forward_kinematics,
    inverse_kinematics,
    knee_position,
    load_leg_geometries,
)

ROBOTS = ("a1", "mini_cheetah")


@pytest.fixture(scope="module", params=ROBOTS)
def robot(request):
    return request.param, load_leg_geometries(None, request.param)


def _pose(geom, n, seed):
    """URDF angles on the IK's branch: the knee bent its way by 0.3-2.4 rad, the thigh within +-1 rad of down,
    the foot below the thigh axis in the leg's plane."""
    rng = np.random.default_rng(seed)
    t, a = rng.uniform(-1.0, 1.0, 4 * n), rng.uniform(-0.6, 0.6, 4 * n)
    k = geom.knee_sign * rng.uniform(0.3, 2.4, 4 * n)
    below = geom.thigh_length * np.cos(t) + geom.shank_length * np.cos(t + k) > 0.02
    return (np.stack([t, a, k], axis=-1) * np.asarray(geom.sense))[below][:n]


def test_ik_inverts_fk_and_returns_the_same_angles(robot):
    _, geoms = robot
    for i, geom in enumerate(geoms.values()):
        q = _pose(geom, 300, i)
        p = forward_kinematics(geom, q)
        q_back = inverse_kinematics(geom, p, check_limits=False)
        np.testing.assert_allclose(q_back, q, atol=1e-9)
        np.testing.assert_allclose(forward_kinematics(geom, q_back), p, atol=1e-12)


def test_the_stand_pose_puts_each_toe_under_its_thigh_axis(robot):
    name, geoms = robot
    stand = load_yaml(f"{name}.yaml")["simulation"]["physics"]["reset"]["stand_pose_deg"]
    for leg, geom in geoms.items():
        q = np.radians([stand["front" if geom.is_front else "hind"][r] for r in ("j1", "j2", "j3")])
        p = forward_kinematics(geom, q)
        assert p[0] == pytest.approx(geom.hip[0], abs=0.04)        # under the hip (thigh 45 deg back, knee 90)
        assert abs(p[1]) == pytest.approx(abs(geom.hip[1]) + geom.abduction_offset, abs=1e-9)
        assert p[2] < -0.25
        knee = knee_position(geom, q)
        assert knee[0] < geom.hip[0] and knee[2] > p[2]            # the knee behind and above the toe


def test_joint_senses_follow_the_urdf(robot):
    """A1 (axes +y): a positive thigh angle swings the foot backward. Mini Cheetah (axes -y): forward. Positive
    abduction (axis +x on both) moves every foot towards +y."""
    name, geoms = robot
    geom = geoms["LF"]
    base = np.array([0.0, 0.0, -1.2]) * np.asarray(geom.sense)
    p0 = forward_kinematics(geom, base)
    dx = forward_kinematics(geom, base + [0.05, 0, 0])[0] - p0[0]
    dy = forward_kinematics(geom, base + [0, 0.05, 0])[1] - p0[1]
    assert (dx < 0) == (name == "a1") and dy > 0


def test_leg_chains_solve_all_feet_at_once_and_flag_points_out_of_reach(robot):
    name, geoms = robot
    legs = list(geoms.values())
    chains = LegChains(legs)
    q = np.array([_pose(g, 1, k)[0] for k, g in enumerate(legs)])
    feet = np.array([forward_kinematics(g, qk) for g, qk in zip(legs, q)])
    q_back, out = chains.inverse(feet)
    np.testing.assert_allclose(q_back, q, atol=1e-9)
    assert not out.any()
    far = feet.copy()
    far[1, 2] -= 1.0                                          # a metre below the leg's reach
    far[2] = np.asarray(legs[2].hip) + [0.15, 0.0, -0.03]        # closer to the axis than the thigh's offset
    q_far, out = chains.inverse(far)
    assert out.tolist() == [False, True, True, False] and np.all(np.isfinite(q_far))
    with pytest.raises(UnreachableTargetError, match="hip-to-foot distance"):
        inverse_kinematics(legs[1], far[1])
    with pytest.raises(UnreachableTargetError, match="thigh's offset"):
        inverse_kinematics(legs[2], far[2])


@pytest.mark.parametrize("key,value,allowed", [
    ("chain", "knee_first", "one of ['pitch_first', 'abduction_first']"),
    ("joint_sense", {"j1": 2, "j2": 1, "j3": 1}, "j1: 1 or -1"),
    ("knee_points", "sideways", "one of ['backward', 'forward']"),
    ("abduction_offset_m", -0.01, ">= 0"),
])
def test_bad_geometry_is_rejected_naming_the_key(key, value, allowed):
    data = load_yaml("a1_geometry.yaml")
    data[key] = value
    with pytest.raises(CpgConfigError, match=key) as err:
        load_leg_geometries(data, "a1")
    assert allowed in str(err.value)


def test_legs_of_two_chains_cannot_share_leg_chains():
    mixed = [load_leg_geometries(None, "a1")["LF"], load_leg_geometries()["RF"]]
    with pytest.raises(CpgConfigError, match="one chain kind"):
        LegChains(mixed)
