"""cpg_core.feedback in the LocomotionController: exact open loop at zero gain, the phase rule's direction,
stale inputs fading out without stopping the rhythm, and rejected inputs."""
import math
from dataclasses import replace

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController
from cpg_core.feedback import (
    SensoryFeedback,
    feedback_config_from_dict,
    load_feedback_config,
    roll_pitch_of_quaternion,
    tilt_from_gravity,
)
from cpg_core.profile import load_robot_profile

DT = 0.005
SHIPPED = load_feedback_config("feedback.yaml")
ZERO = SHIPPED.scaled(phase=0.0, posture=0.0)


def controller(gait: str = "trot", mapping: str = "sim_gaits") -> LocomotionController:
    return LocomotionController(gait=gait, mapping=mapping)


def feed(ctrl: LocomotionController, loads=(5.0, 0.0, 0.0, 5.0), tilt=(0.3, -0.25, 2.0, 1.8)) -> None:
    ctrl.feedback.set_loads(loads)
    ctrl.feedback.set_attitude(*tilt)


def test_zero_gains_are_exactly_the_open_loop_controller():
    plain, closed, off = controller(), controller(), controller()
    closed.enable_feedback(ZERO)
    off.enable_feedback(replace(SHIPPED, enabled=False))   # gains set, feedback switched off in the file
    for k in range(400):   # 2 s, with a gait switch in the middle
        if k == 200:
            for c in (plain, closed, off):
                c.set_gait("walk")
        expected = plain.step(DT)
        for c in (closed, off):
            feed(c)
            got = c.step(DT)
            assert np.max(np.abs(got.positions - expected.positions)) <= 1e-12
            assert np.max(np.abs(got.velocities - expected.velocities)) <= 1e-12
            assert np.max(np.abs(c.network.theta - plain.network.theta)) <= 1e-12
    assert closed.feedback.status()["phase"].state == "off"


@pytest.mark.parametrize("mapping", ["sim_gaits", "sim_feet"])
@pytest.mark.parametrize("quarter", [0, 2])
def test_a_loaded_leg_is_held_near_lift_off_and_advanced_late_in_swing(quarter, mapping):
    # Rule: dtheta/dt += -sigma L cos(theta_J1 - psi). Load only LF where cos > 0 (around its lift-off phase psi)
    # -> LF falls behind the open-loop controller; half a cycle later (cos < 0) -> LF runs ahead. psi is the
    # controller's mapping's own (sim_feet's trot lifts its front feet at 0.60, sim_gaits' at 0.85: a quarter
    # cycle apart, where the other table's psi would give cos = 0 and no lead at all).
    cfg = replace(SHIPPED.scaled(posture=0.0), fade_s=0.05)
    plain, closed = controller(mapping=mapping), controller(mapping=mapping)
    fb = closed.enable_feedback(replace(cfg.for_mapping(mapping), sigma_rad_s=8.0, gait_sigma_rad_s={}))   # every gait
    lf = closed.topology.j1["LF"]
    psi = 2 * math.pi * cfg.liftoff_table(mapping)["trot"]["front"]
    assert (cfg.liftoff_table(mapping) is cfg.liftoff_phase_cycles) == (mapping == "sim_gaits")
    assert fb.liftoff_phases["LF"] == pytest.approx(cfg.liftoff_table(mapping)["trot"]["front"])
    assert fb.liftoff_phases["RH"] == pytest.approx(cfg.liftoff_table(mapping)["trot"]["hind"])
    # start where theta_LF - psi = quarter * pi/2 (0: just at lift-off, cos = 1; 2: half a cycle away, cos = -1)
    while abs(math.remainder(plain.network.theta[lf] - psi - quarter * math.pi / 2, 2 * math.pi)) > 0.05:
        plain.step(DT)
        closed.step(DT)
    for _ in range(20):   # 0.1 s with the LF foot carrying all the weight
        fb.set_loads([3.0, 0.0, 0.0, 0.0])
        plain.step(DT)
        closed.step(DT)
    lead = math.remainder(closed.network.theta[lf] - plain.network.theta[lf], 2 * math.pi)
    assert (lead < -0.05) if quarter == 0 else (lead > 0.05)
    # the whole leg moves (the term acts on J1, J2 and J3 alike; the body coupling pulls J1 back the most),
    # the unloaded RF leg much less
    knee = closed.profile.index(closed.profile.joint("LF", "j3").name)
    knee_lead = math.remainder(closed.network.theta[knee] - plain.network.theta[knee], 2 * math.pi)
    assert knee_lead * lead > 0 and abs(knee_lead) >= abs(lead)
    rf = closed.topology.j1["RF"]
    assert abs(math.remainder(closed.network.theta[rf] - plain.network.theta[rf], 2 * math.pi)) < abs(lead) / 2


def test_a_stale_sensor_fades_its_term_out_and_the_rhythm_goes_on():
    cfg = replace(SHIPPED, sigma_rad_s=6.0, timeout_s=0.1, fade_s=0.2)
    ctrl = controller()
    fb = ctrl.enable_feedback(cfg)
    for _ in range(60):   # 0.3 s of fresh inputs: both terms fade fully in
        feed(ctrl)
        ctrl.step(DT)
    status = fb.status()
    assert status["phase"].state == status["posture"].state == "active" and status["phase"].weight == 1.0
    assert np.any(fb.correction != 0.0)
    weights = []
    for _ in range(80):   # 0.4 s without any input
        ctrl.step(DT)
        weights.append(fb.status()["phase"].weight)
    status = fb.status()
    assert status["phase"].state == status["posture"].state == "stale"
    assert status["phase"].age_s == pytest.approx(0.4 + DT, abs=1e-9)   # the last input came before a step
    w = np.array(weights)
    assert np.all(np.diff(w) <= 0) and w[0] == 1.0 and w[-1] == 0.0   # faded, not dropped: 20 steps at 1.0 ...
    assert np.max(-np.diff(w)) <= DT / cfg.fade_s + 1e-12             # ... then at most 1/fade_s per second
    assert not fb.phase_engaged and not np.any(fb.correction)
    # the rhythm goes on at the oscillators' own frequency
    lf = ctrl.topology.j1["LF"]
    before = ctrl.network.theta[lf]
    ctrl.step(0.05)
    assert math.remainder(ctrl.network.theta[lf] - before, 2 * math.pi) == pytest.approx(
        2 * math.pi * 2.0 * 0.05, rel=0.05)
    # an input back: active again and fading back in
    feed(ctrl)
    ctrl.step(DT)
    assert fb.status()["phase"].state == "active" and 0.0 < fb.status()["phase"].weight < 1.0


@pytest.mark.parametrize("loads, match", [
    ([1.0, float("nan"), 0.0, 0.0], r"foot loads of \['RF'\] = \[nan\] is not allowed: expected finite loads"),
    ([1.0, 0.0, 0.0], r"foot loads = \[1.0, 0.0, 0.0\] is not allowed: expected 4 numbers in leg order"),
    ([1.0, -2.0, 0.0, 0.0], r"foot loads of \['RF'\] = \[-2.0\] is not allowed"),
    (["1", 0, 0, 0], r"foot loads = \['1', 0, 0, 0\] is not allowed"),
])
def test_invalid_loads_are_rejected_with_the_reason_and_change_nothing(loads, match):
    ctrl = controller()
    fb = ctrl.enable_feedback(SHIPPED)
    fb.set_loads([1.0, 1.0, 0.0, 0.0])
    ctrl.step(DT)
    stamp = fb.terms["phase"].stamp
    with pytest.raises(CpgConfigError, match=match):
        fb.set_loads(loads)
    assert fb.terms["phase"].stamp == stamp and np.array_equal(fb._loads, [0.5, 0.5, 0.0, 0.0])


@pytest.mark.parametrize("args, match", [
    ((float("nan"), 0.0), r"trunk roll = nan is not allowed: expected a finite number in \[-1.5708, 1.5708\] rad"),
    ((0.0, 4.0), r"trunk pitch = 4.0 is not allowed"),
    ((0.0, 0.0, 1.0, None), r"trunk rates = \(1.0, None\) is not allowed: expected both"),
    ((0.0, 0.0, None, 1.0), r"trunk rates = \(None, 1.0\) is not allowed: expected both"),
    ((0.0, 0.0, float("inf"), 0.0), r"trunk roll rate = inf is not allowed"),
])
def test_invalid_attitudes_are_rejected_with_the_reason(args, match):
    fb = controller().enable_feedback(SHIPPED)
    with pytest.raises(CpgConfigError, match=match):
        fb.set_attitude(*args)
    assert fb.status()["posture"].state == "waiting"


@pytest.mark.parametrize("data, match", [
    ({"phase": {"sigma_rad_s": -1.0}}, r"phase.sigma_rad_s = -1.0 is not allowed"),
    ({"posture": {"roll_gain": {"j4": 1.0}}},
     r"posture.roll_gain = \{'j4': 1.0\} is not allowed: expected a mapping of"),
    ({"timeout_s": 0.0}, r"timeout_s = 0.0 is not allowed"),
    ({"enabled": "yes"}, r"enabled = 'yes' is not allowed: expected true or false"),
    ({"phase": {"liftoff_phase_cycles": {"trot": {"front": 0.5, "hind": 0.5}}}},
     r"liftoff_phase_cycles = .* `default`"),
    ({"phase": {"mappings": {"sim_feet": {"sigma_rad_s": 1.0}}}},
     r"phase.mappings = .* one of the keys .* top-level `mappings`"),
    ({"mappings": {"sim_feet": {"sigma_rad_s": 1.0}}},
     r"mappings.sim_feet = .* to \{phase: \{...\}, posture: \{...\}\}"),
    ({"mappings": {"sim_feet": {"posture": {"gain": 1.0}}}},
     r"mappings.sim_feet.posture = \{'gain': 1.0\} is not allowed: expected a mapping of keys among \['roll_gain'"),
    ({"mappings": {"sim_feet": {"phase": {"liftoff_phase_cycles": {"default": {"front": 1.5, "hind": 0.5}}}}}},
     r"mappings.sim_feet.phase.liftoff_phase_cycles.default.front = 1.5 is not allowed"),
    ({"feedback_gain": 1.0}, r"feedback_gain = 1.0 is not allowed: expected one of the keys"),
    ({"phase": {"sigma_rad_s": {"trot": 1.0}}},
     r"phase.sigma_rad_s = \{'trot': 1.0\} is not allowed: expected a gain in rad/s, or a mapping of gait names"),
    ({"phase": {"sigma_rad_s": {"trot": -1.0, "default": 2.0}}}, r"phase.sigma_rad_s.trot = -1.0 is not allowed"),
    ({"phase": {"liftoff_phase_cycles": {"default": {"front": 0.5, "mid": 0.5}}}},
     r"liftoff_phase_cycles.default = .* expected \{front: cycles, hind: cycles\}"),
])
def test_invalid_config_is_rejected_with_the_reason(data, match):
    with pytest.raises(CpgConfigError, match=match):
        feedback_config_from_dict(data)


def test_a_mapping_has_its_own_values_where_it_names_them_and_they_scale_with_the_others():
    data = {"phase": {"sigma_rad_s": 3.0, "liftoff_phase_cycles": {"default": {"front": 0.7, "hind": 0.8}}},
            "posture": {"roll_gain": {"j3": 3.0}, "tilt_deadband_rad": 0.2},
            "mappings": {"feet": {"phase": {"sigma_rad_s": 1.0}, "posture": {"roll_gain": {"j2": 0.5}}}}}
    cfg = feedback_config_from_dict(data)
    own, common = cfg.for_mapping("feet"), cfg.for_mapping("joints")
    assert common is cfg and common.sigma_rad_s == 3.0 and common.roll_gain["j3"] == 3.0
    assert own.sigma_rad_s == 1.0 and own.roll_gain == {"j1": 0.0, "j2": 0.5, "j3": 0.0}
    assert own.tilt_deadband_rad == 0.2 and own.liftoff_phase_cycles == cfg.liftoff_phase_cycles   # not named
    half = cfg.scaled(phase=0.5, posture=2.0)
    assert half.for_mapping("feet").sigma_rad_s == 0.5 and half.for_mapping("feet").roll_gain["j2"] == 1.0
    assert half.for_mapping("joints").sigma_rad_s == 1.5
    zero = cfg.scaled(phase=0.0, posture=0.0).for_mapping("feet")
    assert zero.sigma_rad_s == 0.0 and not any(v for g in zero.posture_gains for v in g.values())
    # the controller of that mapping runs with its own values
    fb = SensoryFeedback(load_robot_profile("aibo_ers7"), cfg, mapping="feet")
    assert fb.config.sigma_rad_s == 1.0
    # the shipped file: the foot path has its own load gain and lift-off phases, the joint mappings the common ones
    assert SHIPPED.for_mapping("sim_gaits") is SHIPPED
    assert SHIPPED.for_mapping("sim_feet").sigma_rad_s == 2.0 != SHIPPED.sigma_rad_s
    assert SHIPPED.for_mapping("sim_feet").sigma_for("trot") == 1.0   # the trot on the foot path: its own


def test_a_gait_can_have_a_load_gain_of_its_own():
    data = {"phase": {"sigma_rad_s": 3.0},
            "mappings": {"feet": {"phase": {"sigma_rad_s": {"trot": 1.0, "default": 2.0}}}}}
    cfg = feedback_config_from_dict(data)
    feet = cfg.for_mapping("feet")
    assert (feet.sigma_for("trot"), feet.sigma_for("walk"), cfg.sigma_for("trot")) == (1.0, 2.0, 3.0)
    assert cfg.scaled(phase=0.5).for_mapping("feet").sigma_for("trot") == 0.5   # the run-time scale acts on it too
    # the controller's feedback uses the gait's own gain, from the switch on
    ctrl = controller(gait="walk", mapping="sim_feet")
    own = {"sim_feet": {"phase": {"sigma_rad_s": {"trot": 0.0, "default": 2.0}}}}
    fb = ctrl.enable_feedback(feedback_config_from_dict({"phase": {"sigma_rad_s": 3.0}, "mappings": own}))
    feed(ctrl)
    ctrl.step(DT)
    assert fb.sigma_rad_s == 2.0 and fb.phase_engaged
    ctrl.set_gait("trot")
    ctrl.step(DT)
    assert fb.sigma_rad_s == 0.0 and not fb.phase_engaged and not fb.phase_rate.any()
    assert fb.status()["phase"].state == "off"


def test_the_posture_reflex_signs_each_joint_by_its_side_and_its_end():
    # dcentre = side_sign * roll_gain * roll + fore_sign * pitch_gain * pitch (no dead band, no rate limit here)
    cfg = feedback_config_from_dict({"fade_s": 0.01, "timeout_s": 10.0,
                                     "posture": {"roll_gain": {"j3": 1.0}, "pitch_gain": {"j1": 1.0},
                                                 "max_correction_rad": 0.5, "rate_limit_rad_s": 1000.0}})
    ctrl = controller()
    fb = ctrl.enable_feedback(cfg)
    profile = ctrl.profile
    for _ in range(20):
        fb.set_attitude(0.2, 0.1)
        ctrl.step(DT)
    for k, joint in enumerate(profile.joints):
        expected = {"j1": profile.fore_sign(joint.leg) * 0.1, "j2": 0.0, "j3": profile.side_sign(joint.leg) * 0.2}
        assert fb.correction[k] == pytest.approx(expected[joint.role], abs=1e-9), joint.name


def test_the_phase_term_is_capped_and_the_posture_correction_is_rate_limited():
    cfg = feedback_config_from_dict({"enabled": True, "fade_s": 0.01, "timeout_s": 10.0,
                                     "phase": {"sigma_rad_s": 100.0, "max_rate_fraction": 0.3},
                                     "posture": {"roll_gain": {"j3": 1.0}, "max_correction_rad": 0.5,
                                                 "rate_limit_rad_s": 2.0}})
    assert feedback_config_from_dict({}).enabled          # a file without `enabled` is on
    ctrl = controller()
    fb = ctrl.enable_feedback(cfg)
    omega = 2 * math.pi * ctrl.frequency_hz
    worst, corrections = 0.0, []
    for _ in range(40):                                    # 0.2 s: the whole weight on LF, trunk rolled 0.3 rad
        fb.set_loads([1.0, 0.0, 0.0, 0.0])
        fb.set_attitude(0.3, 0.0)
        ctrl.step(DT)
        worst = max(worst, float(np.max(np.abs(fb.phase_rate))))
        corrections.append(float(np.max(np.abs(fb.correction))))
    assert 0.25 * omega < worst <= 0.3 * omega + 1e-9      # sigma 100 rad/s would be far beyond the cap
    steps = np.diff([0.0] + corrections)
    assert np.max(steps) <= 2.0 * DT + 1e-9 and corrections[-1] == pytest.approx(0.3)


def test_roll_and_pitch_of_a_quaternion():
    roll, pitch, yaw = 0.3, -0.2, 0.5             # ZYX, as PyBullet and tf2 compose them
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    q = (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
         cr * cp * cy + sr * sp * sy)
    assert roll_pitch_of_quaternion(*q) == pytest.approx((roll, pitch))
    assert roll_pitch_of_quaternion(*(1.4 * v for v in q)) == pytest.approx((roll, pitch))   # normalised first
    for scale in (0.5, 1.5, 0.0):
        with pytest.raises(CpgConfigError, match="a unit quaternion"):
            roll_pitch_of_quaternion(*(scale * v for v in q))


def test_tilt_from_the_accelerometer():
    roll, pitch = tilt_from_gravity([0.0, 9.81 * math.sin(0.2), 9.81 * math.cos(0.2)])
    assert roll == pytest.approx(0.2) and pitch == pytest.approx(0.0)
    roll, pitch = tilt_from_gravity([-9.81 * math.sin(0.1), 0.0, 9.81 * math.cos(0.1)])   # nose down: gravity on -x
    assert roll == pytest.approx(0.0) and pitch == pytest.approx(0.1)
    with pytest.raises(CpgConfigError, match="at least 1 m/s"):
        tilt_from_gravity([0.0, 0.0, 0.0])
