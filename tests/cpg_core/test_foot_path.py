"""Foot-path mapping (cpg_core.foot_path): the feet follow their loci, the joints come from inverse kinematics,
the targets stay continuous through switches and commands, and bad files are refused with the key named."""
import copy
import math

import numpy as np
import pytest

from cpg_core.config import load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.errors import CpgConfigError
from cpg_core.foot_path import FIELDS, FootPathMapper
from cpg_core.kinematics import forward_kinematics, load_leg_geometries
from cpg_core.mapping import mapping_from_dict
from cpg_core.profile import load_robot_profile

PROFILE = load_robot_profile("aibo_ers7")
DT = 0.005


@pytest.fixture(scope="module")
def data():
    return load_yaml("mapping_sim_feet.yaml")


def _values(mapping, gait):
    return mapping.for_gait(gait).foot_path.values


def _field(values, name, leg=0):
    return values[FIELDS.index(name), leg]


def _feet_by_fk(angles):
    geoms = load_leg_geometries(None, PROFILE)
    return np.array([forward_kinematics(geoms[leg], angles[3 * i:3 * i + 3]) for i, leg in enumerate(PROFILE.legs)])


def test_the_feet_follow_the_locus_through_touchdown_lift_off_and_mid_swing(data):
    mapping = mapping_from_dict(data, PROFILE)
    values = _values(mapping, "trot")
    mapper = FootPathMapper(PROFILE, np.array([0, 3, 6, 9]))
    hip = mapper.chains.hip
    def per_leg(name):
        return values[FIELDS.index(name)]
    duty, length = per_leg("duty_factor"), per_leg("step_length_m")
    height, stance = per_leg("step_height_m"), per_leg("stance_height_m")
    one = np.ones(4)
    trim = values[FIELDS.index("touchdown_phase_cycles")]   # the locus runs this far ahead of the oscillator
    for phase, dx, dz in ((0.0, length / 2, 0.0),                        # touchdown: front of the stride
                          (duty, -length / 2, 0.0),                      # lift-off: back of the stride
                          (duty + (1 - duty) / 2, 0.0, height)):         # mid-swing: the arch's top
        angles, out = mapper.joints(values, phase - trim, one, one)
        assert out == 0
        feet = _feet_by_fk(angles)
        neutral = hip[:, 0] + values[FIELDS.index("neutral_x_m")]
        np.testing.assert_allclose(feet[:, 0], neutral + dx, atol=1e-9)
        np.testing.assert_allclose(feet[:, 2], hip[:, 2] - values[FIELDS.index("stance_height_m")] + dz,
                                   atol=1e-9)
    # mid-stance presses into the ground by ground_press_m
    angles, _ = mapper.joints(values, duty / 2 - trim, one, one)
    np.testing.assert_allclose(_feet_by_fk(angles)[:, 2], -stance - per_leg("ground_press_m"), atol=1e-9)


def test_the_stance_pose_puts_every_foot_on_its_neutral_point_and_a_stop_returns_there(data):
    mapping = mapping_from_dict(data, PROFILE)
    values = _values(mapping, "trot")
    feet = _feet_by_fk(mapping.for_gait("trot").centre)
    hip = FootPathMapper(PROFILE, np.zeros(4, dtype=int)).chains.hip
    np.testing.assert_allclose(feet[:, 0], hip[:, 0] + values[FIELDS.index("neutral_x_m")], atol=1e-9)
    np.testing.assert_allclose(np.abs(feet[:, 1]) - np.abs(hip[:, 1]), values[FIELDS.index("lateral_m")], atol=1e-9)
    c = LocomotionController(mapping=mapping, gait="trot")
    for _ in range(200):
        c.step(DT)
    assert np.ptp(c.targets.positions - mapping.for_gait("trot").centre) > 0.1   # walking, away from the stance
    c.stop()
    for _ in range(600):
        c.step(DT)
    np.testing.assert_allclose(c.targets.positions, mapping.for_gait("trot").centre, atol=1e-3)


def _stride(c, leg=0, ticks=400):
    """Fore-aft travel of one foot over two cycles at 2 Hz."""
    xs = []
    for _ in range(ticks):
        xs.append(_feet_by_fk(c.step(DT).positions)[leg, 0])
    return np.ptp(xs[200:])


def test_the_amplitude_command_and_the_steering_scale_the_stride(data):
    mapping = mapping_from_dict(data, PROFILE)
    base = _stride(LocomotionController(mapping=mapping, gait="trot"))
    # at amplitude 1 the stride is the locus's own step length (the oscillator's radius over R_ref is 1)
    length = mapping.for_gait("trot").foot_path.at(2.0, 1.0).values[FIELDS.index("step_length_m"), 0]
    assert base == pytest.approx(length, rel=0.03), (base, length)
    wide = _stride(LocomotionController(mapping=mapping_from_dict(data, PROFILE), gait="trot", amplitude=1.2))
    assert wide == pytest.approx(1.2 * base, rel=0.02)
    c = LocomotionController(mapping=mapping_from_dict(data, PROFILE), gait="trot")
    in_phase = np.ones(12)
    right_j1 = [PROFILE.index(PROFILE.joint(leg, "j1").name) for leg in PROFILE.legs if not PROFILE.is_left(leg)]
    in_phase[right_j1] = 0.5
    c.set_swing_modulation(in_phase, np.zeros(12))
    right = PROFILE.legs.index(next(leg for leg in PROFILE.legs if not PROFILE.is_left(leg)))
    assert _stride(c, leg=right) == pytest.approx(0.5 * base, rel=0.03)


def test_the_published_velocity_is_the_derivative_of_the_positions(data):
    c = LocomotionController(mapping=mapping_from_dict(data, PROFILE), gait="walk")
    for _ in range(100):
        c.step(DT)
    c.set_gait("trot")   # through a switch, where the blend moves the loci too
    errs, scale = [], []
    prev = c.step(DT / 10).positions.copy()
    for _ in range(1000):
        t = c.step(DT / 10)
        fd = (t.positions - prev) / (DT / 10)
        errs.append(np.abs(fd - t.velocities))
        scale.append(np.abs(fd))
        prev = t.positions.copy()
    # Away from the stance/swing corners (a kink in the locus) the two agree closely.
    assert np.median(errs) < 0.02 * np.median(scale) + 1e-3


def test_targets_stay_continuous_through_every_switch_between_foot_path_gaits(data):
    d = copy.deepcopy(data)   # loci that differ from gait to gait, so a switch without the blend would jump
    for k, gait in enumerate(("walk", "trot", "pace", "bound")):
        d["gaits"][gait]["foot_path"] = {"stance_height_m": 0.09 + 0.006 * k, "step_length_m": 0.07 - 0.01 * k,
                                         "front": {"neutral_x_m": 0.02 + 0.01 * k}}
    mapping = mapping_from_dict(d, PROFILE)
    steady = LocomotionController(mapping=mapping, gait="walk")
    steps = []
    for _ in range(400):
        prev = steady.targets.positions.copy()
        steps.append(np.max(np.abs(steady.step(DT).positions - prev)))
    largest_steady = max(steps)
    for new in ("trot", "pace", "bound"):
        c = LocomotionController(mapping=mapping, gait="walk")
        for _ in range(200):
            c.step(DT)
        c.set_gait(new)
        jumps = []
        while c.transition_in_progress or len(jumps) < 200:
            prev = c.targets.positions.copy()
            jumps.append(np.max(np.abs(c.step(DT).positions - prev)))
        assert max(jumps) < 2.0 * largest_steady, new


def test_a_schedule_moves_the_locus_with_the_frequency(data):
    d = copy.deepcopy(data)
    d["gaits"]["trot"]["foot_path"] = {"step_length_m": {"frequency_hz": [1.5, 2.5], "values": [0.02, 0.06]}}
    mapping = mapping_from_dict(d, PROFILE)
    path = mapping.for_gait("trot").foot_path
    assert _field(path.at(2.0, 1.0).values, "step_length_m") == pytest.approx(0.04)
    assert _field(path.at(2.0, 1.0).d_df, "step_length_m") == pytest.approx(0.04)
    assert _stride(LocomotionController(mapping=mapping, gait="trot", frequency_hz=2.5)) > \
        2.5 * _stride(LocomotionController(mapping=mapping, gait="trot", frequency_hz=1.5))


def test_a_foot_out_of_reach_saturates_and_is_counted_never_nan(data):
    d = copy.deepcopy(data)
    d["gaits"]["trot"]["foot_path"] = {"stance_height_m": 0.2}   # beyond the 0.136 m leg
    c = LocomotionController(mapping=mapping_from_dict(d, PROFILE), gait="trot")
    t = c.step(DT)
    assert np.all(np.isfinite(t.positions)) and np.all(np.isfinite(t.velocities))
    assert t.clamped >= 4


@pytest.mark.parametrize("change, names", [
    (lambda d: d["foot_path"].pop("duty_factor"), "duty_factor"),
    (lambda d: d["foot_path"].update(duty_factor=0.95), "duty_factor"),
    (lambda d: d["foot_path"].update(step_height_m=math.nan), "step_height_m"),
    (lambda d: d["foot_path"].update(duty_factor=0.05), "duty_factor"),
    (lambda d: d["foot_path"].update(lateral_m=1.5), "lateral_m"),
    (lambda d: d["foot_path"].update(ground_press_m=0.2), "ground_press_m"),
    (lambda d: d["foot_path"]["hind"].update(touchdown_phase_cycles=1.5), "touchdown_phase_cycles"),
    (lambda d: d["foot_path"]["front"].update(knee=1.0), "front"),
    (lambda d: d.update(joints={"j1": {"centre_deg": 0, "gain_deg": 1}}), "joints"),
    (lambda d: d["gaits"]["trot"].update(legs={}), "gaits.trot"),
    (lambda d: d["gaits"]["trot"].update(foot_path={"lift_exponent": {"frequency_hz": [2.0], "values": [0.5]}}),
     "lift_exponent"),
])
def test_a_bad_foot_path_is_refused_naming_the_key(data, change, names):
    d = copy.deepcopy(data)
    change(d)
    with pytest.raises(CpgConfigError) as err:
        mapping_from_dict(d, PROFILE, source="mapping_sim_feet.yaml")
    assert names in str(err.value)


def test_a_profile_without_leg_geometry_cannot_use_a_foot_path(data):
    import dataclasses
    bare = dataclasses.replace(PROFILE, leg_geometry=None)
    with pytest.raises(CpgConfigError, match="leg_geometry"):
        mapping_from_dict(data, bare)


def test_a_turn_differential_sweeps_the_feet_along_the_rotation_it_asks_for(data):
    """turn_sweep 1: with right strides 1 + k and left 1 - k the feet also move sideways by x / |y| k L over the
    stride, front and hind feet opposite ways (a left turn: front feet from left to right during stance)."""
    mapping = mapping_from_dict(data, PROFILE)
    values = np.array(_values(mapping, "trot"))
    values[FIELDS.index("turn_sweep")] = 1.0
    mapper = FootPathMapper(PROFILE, np.array([0, 3, 6, 9]))
    k = 0.2
    stride = np.array([1 + k if not PROFILE.is_left(leg) else 1 - k for leg in PROFILE.legs])
    assert mapper.turn(stride) == pytest.approx(k)
    one = np.ones(4)
    trim = values[FIELDS.index("touchdown_phase_cycles")]
    duty = values[FIELDS.index("duty_factor")]
    touchdown = mapper.feet(values, -trim, stride, one, k)
    lift_off = mapper.feet(values, duty - trim, stride, one, k)
    x = mapper.chains.hip[:, 0] + values[FIELDS.index("neutral_x_m")]
    half_width = np.abs(mapper.chains.hip[:, 1]) + values[FIELDS.index("lateral_m")]
    np.testing.assert_allclose(touchdown[:, 1] - lift_off[:, 1], x / half_width * k * values[FIELDS.index("step_length_m")],
                               atol=1e-12)
    front = [PROFILE.legs.index(leg) for leg in PROFILE.legs if PROFILE.is_front(leg)]
    assert np.all((touchdown[:, 1] - lift_off[:, 1])[front] > 0)            # front feet sweep right in stance
    values[FIELDS.index("turn_sweep")] = 0.0
    np.testing.assert_allclose(mapper.feet(values, -trim, stride, one, k)[:, 1],
                               mapper.feet(values, duty - trim, stride, one, k)[:, 1], atol=1e-12)


def test_sway_leans_the_trunk_away_from_a_swinging_foot_and_only_while_it_swings(data):
    """sway_m on LF alone: at LF's mid-swing every foot moves sway_m towards LF's hip (the trunk away from LF);
    at LF's mid-stance and at a stop nothing moves; a file without sway_m loads with 0 (older files unchanged)."""
    mapping = mapping_from_dict(data, PROFILE)
    values = np.array(_values(mapping, "trot"))
    assert np.all(values[FIELDS.index("sway_m")] == 0.0)
    mapper = FootPathMapper(PROFILE, np.array([0, 3, 6, 9]))
    lf = PROFILE.legs.index("LF")
    duty, trim = values[FIELDS.index("duty_factor")], values[FIELDS.index("touchdown_phase_cycles")]
    one = np.ones(4)
    phase = np.full(4, duty[lf] / 2) - trim             # every leg mid-stance ...
    mid_swing = phase.copy()
    mid_swing[lf] = duty[lf] + (1 - duty[lf]) / 2 - trim[lf]   # ... but LF mid-swing
    still = mapper.feet(values, mid_swing, one, one)
    values[FIELDS.index("sway_m"), lf] = 0.02
    shift = mapper.feet(values, mid_swing, one, one) - still
    hip = mapper.chains.hip[lf, :2] - np.mean(mapper.chains.hip[:, :2], axis=0)
    np.testing.assert_allclose(shift[:, :2], np.tile(0.02 * hip / np.linalg.norm(hip), (4, 1)), atol=1e-12)
    assert np.all(shift[:, 2] == 0.0) and hip[0] > 0 and hip[1] > 0   # LF: forward and left of the centre
    mid_stance = mapper.feet(values, phase, one, one)
    values[FIELDS.index("sway_m"), lf] = 0.0
    np.testing.assert_allclose(mid_stance, mapper.feet(values, phase, one, one), atol=1e-12)
    values[FIELDS.index("sway_m"), lf] = 0.02
    np.testing.assert_allclose(mapper.stance_pose(values), mapping.for_gait("trot").centre, atol=1e-12)


def test_a_negative_sway_is_refused_naming_the_value_and_the_range(data):
    d = copy.deepcopy(data)
    d["gaits"]["walk"]["foot_path"]["sway_m"] = -0.01
    with pytest.raises(CpgConfigError, match=r"sway_m.*-0.01.*\[0, 0.1\] m"):
        mapping_from_dict(d, PROFILE, source="mapping_sim_feet.yaml")


def test_the_front_and_hind_sections_reach_only_their_own_legs(data):
    """foot_path.front / .hind of the file land on the profile's front / hind legs only (the default gait, no
    gait override): the front feet 38 mm ahead of their hips, the hind ones 44 mm behind."""
    values = mapping_from_dict(data, PROFILE).resolved[None].foot_path.values
    neutral = values[FIELDS.index("neutral_x_m")]
    for i, leg in enumerate(PROFILE.legs):
        end = "front" if PROFILE.is_front(leg) else "hind"
        assert neutral[i] == data["foot_path"][end]["neutral_x_m"], (leg, neutral[i])
    assert data["foot_path"]["front"]["neutral_x_m"] != data["foot_path"]["hind"]["neutral_x_m"]


@pytest.mark.parametrize("sway", [0.0, 0.02])
def test_copies_of_the_legs_solve_as_each_alone(data, sway):
    """The tick solves the state now and a step ahead as two copies of the legs at once (`targets`): each
    copy's feet, joint angles and out-of-reach count are those of its own call, with and without sway."""
    values = np.array(_values(mapping_from_dict(data, PROFILE), "walk"))
    values[FIELDS.index("sway_m")] = sway
    mapper = FootPathMapper(PROFILE, np.array([0, 3, 6, 9]))
    rng = np.random.default_rng(7)
    copies = [(values + 0.001 * k, rng.uniform(0, 1, 4), rng.uniform(0.5, 1.2, 4), rng.uniform(0.5, 1, 4),
               rng.uniform(-0.3, 0.3, 4)) for k in range(2)]
    stacked = [np.stack([c[i] for c in copies], axis=1 if i == 0 else 0) for i in range(5)]
    feet = mapper.feet(*stacked)
    angles, out = mapper.joints(*stacked)
    alone = [mapper.joints(*c) for c in copies]
    for k, c in enumerate(copies):
        np.testing.assert_allclose(feet[k], mapper.feet(*c), atol=1e-15)
        np.testing.assert_allclose(angles[k], alone[k][0], atol=1e-12)
    assert out == sum(a[1] for a in alone)
