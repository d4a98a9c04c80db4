"""cpg_core.steering and the controller's swing-modulation hook (no ROS, no simulator)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController, load_robot_profile
from cpg_core.steering import (GaitSpeedMap, HeadingGains, HeadingController, SteeredController, Steering,
                               WindowMean, YawFeedback, load_speed_map, load_steering_config, swing_coefficients)

PROFILE = load_robot_profile("aibo_ers7")
CONFIG = load_steering_config()


def toy_map(gait: str = "walk") -> GaitSpeedMap:
    a = np.array
    return GaitSpeedMap(gait, a([1.0, 2.0, 2.0, 2.5]), a([0.6, 0.6, 1.0, 1.0]), a([0.08, 0.2, 0.3, 0.4]),
                        a([0.5, 1.0, 1.0, 1.2]))


def test_speed_plan_follows_the_path_and_saturates_with_a_reason():
    m = toy_map()
    low, mid, high = m.plan(0.14), m.plan(0.25), m.plan(0.35)
    assert (low.frequency_hz, low.stride) == pytest.approx((1.5, 0.6)) and not low.saturation
    assert (mid.frequency_hz, mid.stride) == pytest.approx((2.0, 0.8))
    assert (high.frequency_hz, high.stride) == pytest.approx((2.25, 1.0)) and not high.saturation
    assert m.yaw_gain(0.14) == pytest.approx(0.75)
    over = m.plan(0.9)
    assert (over.frequency_hz, over.stride) == (2.5, 1.0) and "0.9" in over.saturation and "0.4" in over.saturation
    under = m.plan(0.02)
    assert under.frequency_hz == 1.0 and "below" in under.saturation
    assert m.plan(0.0).saturation == ""   # zero speed (turn in place) is not a saturation
    speeds = np.linspace(0.08, 0.4, 30)
    plans = [m.plan(v) for v in speeds]
    assert all(b.stride >= a.stride and b.frequency_hz >= a.frequency_hz for a, b in zip(plans, plans[1:]))


def test_speed_map_drops_non_monotone_points_and_rejects_a_wrong_turn_sign():
    a = np.array
    m = GaitSpeedMap("walk", a([2.0, 2.0, 2.0]), a([0.0, 0.5, 1.0]), a([0.1, 0.05, 0.3]), a([1.0, 1.0, 1.0]))
    assert m.plan(0.2).stride == pytest.approx(0.5)   # 0.05 at 0.5 was dropped: 0.1 -> 0.3 between 0 and 1
    with pytest.raises(CpgConfigError, match="yaw_gain"):
        GaitSpeedMap("walk", a([2.0]), a([1.0]), a([0.3]), a([-1.0]))
    with pytest.raises(CpgConfigError, match="finite"):
        GaitSpeedMap("walk", a([2.0, 2.5]), a([1.0, 1.0]), a([0.3, math.nan]), a([1.0, 1.0]))


def test_shipped_speed_map_loads_for_every_steerable_gait():
    maps = load_speed_map("sim_tuned", CONFIG)
    assert set(CONFIG.gaits) <= set(maps)
    for m in maps.values():
        lo, hi = m.speed_range_mps
        assert hi > lo and hi > 0.1


def test_swing_coefficients_turn_left_with_longer_right_strides():
    walk = CONFIG.for_gait("walk")
    a, b = swing_coefficients(PROFILE, walk, 1.0, 0.0, CONFIG.coefficient_range)
    assert np.all(a == 1.0) and np.all(b == 0.0)
    a, _ = swing_coefficients(PROFILE, walk, 0.5, 0.2, (0.1, 1.6))
    j1 = {j.leg: a[k] for k, j in enumerate(PROFILE.joints) if j.role == "j1"}
    assert j1["RF"] == j1["RH"] == pytest.approx(0.7) and j1["LF"] == j1["LH"] == pytest.approx(0.3)
    others = [a[k] for k, j in enumerate(PROFILE.joints) if j.role != "j1"]
    assert np.allclose(others, 1.0)   # walk: stride and turn on J1 only
    lo, hi = CONFIG.coefficient_range
    a, _ = swing_coefficients(PROFILE, walk, 0.6, -0.4, (0.4, 1.6))   # right side would be 0.2: both raised
    j1 = {j.leg: a[k] for k, j in enumerate(PROFILE.joints) if j.role == "j1"}
    assert j1["RF"] == pytest.approx(0.4) and j1["LF"] == pytest.approx(1.2)
    a, _ = swing_coefficients(PROFILE, walk, 1.0, 5.0, CONFIG.coefficient_range)
    assert np.max(a) == hi and np.min(a) == lo


def gains() -> HeadingGains:
    return HeadingGains(kp_per_s=2.0, ki_per_s2=0.5, kd=0.0, max_heading_error_rad=0.3, max_reference_lead_rad=0.3,
                        max_integral_rad_s=0.2, filter_s=0.0)


def test_heading_hold_steers_back_towards_the_heading_at_the_start_of_the_command():
    hc = HeadingController(gains())
    assert hc.yaw_rate_demand(0.01, 0.0, YawFeedback(0.5, 0.0)) == pytest.approx(0.0)   # reference = 0.5
    demand = hc.yaw_rate_demand(0.01, 0.0, YawFeedback(0.4, 0.0))   # turned right by 0.1 rad: turn left
    assert demand > 0.19
    hc.yaw_rate_demand(0.01, 0.0, YawFeedback(-2.0, 0.0))   # far off: the reference is dragged to 0.3 rad error
    assert hc.error(-2.0) == pytest.approx(0.3)
    for _ in range(10_000):   # anti-windup: the integral term stays bounded
        hc.yaw_rate_demand(0.01, 0.0, YawFeedback(-2.0, 0.0))
    assert abs(hc.integral * gains().ki_per_s2) <= gains().max_integral_rad_s + 1e-12


def test_heading_reference_integrates_the_yaw_rate_command_and_wraps():
    hc = HeadingController(gains())
    hc.yaw_rate_demand(0.1, 0.5, YawFeedback(math.pi - 0.01, 0.5))
    demand = hc.yaw_rate_demand(0.1, 0.5, YawFeedback(math.pi - 0.01, 0.5))   # robot stuck: it lags by 0.05
    assert hc.error(math.pi - 0.01) == pytest.approx(0.1, abs=1e-9)   # across +-pi without a 2 pi jump
    assert demand > 0.5


def test_heading_reference_carries_over_from_command_to_command_within_a_drive():
    ctrl = LocomotionController(mapping="sim_tuned", gait="walk")
    sc = SteeredController(ctrl, Steering(CONFIG, {"walk": toy_map()}, PROFILE))
    for k in range(100):   # 1 s at 0.5 rad/s; the robot only gets from 0 to 0.4 rad
        sc.drive(0.01, 0.2, 0.5, YawFeedback(0.004 * k, 0.4))
    for _ in range(50):   # straight on: hold the turn's end, not where the robot is
        sc.drive(0.01, 0.2, 0.0, YawFeedback(0.4, 0.0))
    assert sc.steering.heading.reference == pytest.approx(0.5, abs=0.011)
    assert sc.last.differential > 0   # still turning left to make the corner good
    sc.halt()
    sc.drive(0.01, 0.2, 0.0, YawFeedback(0.4, 0.0))   # a new drive starts from the heading the robot has
    assert sc.steering.heading.reference == pytest.approx(0.4)


def test_a_gait_limits_its_turn_differential_to_its_own_peak():
    walk = CONFIG.for_gait("walk")
    assert walk.max_differential < CONFIG.max_differential   # beyond its peak the walk turns less (measured)
    ctrl = LocomotionController(mapping="sim_tuned", gait="walk")
    sc = SteeredController(ctrl, Steering(CONFIG, {"walk": toy_map()}, PROFILE))
    out = sc.drive(0.01, 0.2, 1.5, None)
    assert out.differential == pytest.approx(walk.max_differential) and out.turn_saturated
    assert np.min(out.in_phase) >= walk.coefficient_range[0] - 1e-12


def test_a_feasible_turn_keeps_its_lag_up_to_the_lead_limit_an_infeasible_one_is_dragged_along():
    g = HeadingGains(kp_per_s=2.0, ki_per_s2=0.0, kd=0.0, max_heading_error_rad=0.3, max_reference_lead_rad=0.8,
                     max_integral_rad_s=0.2, filter_s=0.0)
    for feasible, lag in ((True, 0.8), (False, 0.3)):
        hc = HeadingController(g)
        for _ in range(30):   # 3 s at 0.5 rad/s, the robot does not turn at all
            demand = hc.yaw_rate_demand(0.1, 0.5, YawFeedback(0.0, 0.0), feasible=feasible)
        assert hc.error(0.0) == pytest.approx(lag)
        assert demand == pytest.approx(0.5 + 2.0 * 0.3)   # the PI acts on at most max_heading_error_rad


def test_window_mean_removes_the_strides_own_yaw_swing_and_follows_a_step_within_the_window():
    mean = WindowMean(0.5)
    dt = 0.005
    out = [mean(dt, 0.1 + 2.0 * math.sin(2 * math.pi * 2.0 * k * dt)) for k in range(400)]   # 2 Hz, +-2 rad/s
    assert max(abs(v - 0.1) for v in out[100:]) < 0.03
    step = WindowMean(0.5)
    values = [step(dt, 0.0 if k < 100 else 1.0) for k in range(300)]
    assert values[149] == pytest.approx(0.5, abs=0.02) and values[201] == pytest.approx(1.0)


def test_bad_twists_are_rejected_naming_the_component_and_the_allowed_range():
    st = Steering(CONFIG, {"walk": toy_map()}, PROFILE)
    assert st.check_command((0.2, 0.0, 0.0), (0.0, 0.0, -0.3)) == (0.2, -0.3)
    cases = [((math.nan, 0, 0), (0, 0, 0), "linear.x"), ((0.1, 0.2, 0), (0, 0, 0), "linear.y"),
             ((0.1, 0, 0), (0, 0, math.inf), "angular.z"), ((0.1, 0, 0), (0, 0, 99.0), r"angular.z = 99.0.*rad/s"),
             ((-0.2, 0, 0), (0, 0, 0), "backwards"), ((0.1, 0, 0), (0.3, 0, 0), "angular.x")]
    for linear, angular, pattern in cases:
        with pytest.raises(CpgConfigError, match=pattern):
            st.check_command(linear, angular)


def test_swing_modulation_hook_scales_the_swing_and_keeps_the_velocity_consistent():
    plain = LocomotionController(mapping="sim_tuned", gait="walk")
    steered = LocomotionController(mapping="sim_tuned", gait="walk")
    a, b = swing_coefficients(PROFILE, CONFIG.for_gait("walk"), 0.5, 0.0, CONFIG.coefficient_range)
    steered.set_swing_modulation(a, b)   # at once
    p, s = plain.step(0.005), steered.step(0.005)
    centre = plain.mapping.for_gait("walk").centre
    j1 = [k for k, j in enumerate(PROFILE.joints) if j.role == "j1"]
    assert np.allclose(s.positions[j1] - centre[j1], 0.5 * (p.positions[j1] - centre[j1]))
    rest = [k for k in range(12) if k not in j1]
    assert np.allclose(s.positions[rest], p.positions[rest])
    # slewing: the analytic velocity matches the finite difference of the positions
    steered.set_swing_modulation(np.ones(12) * 1.2, np.full(12, 0.3), rate_per_s=2.0)
    dt, prev = 0.002, steered.step(0.002)
    for _ in range(20):
        cur = steered.step(dt)
        fd = (cur.positions - prev.positions) / dt
        mid = 0.5 * (cur.velocities + prev.velocities)
        assert np.allclose(fd, mid, atol=0.05), np.max(np.abs(fd - mid))
        prev = cur
    with pytest.raises(CpgConfigError):
        steered.set_swing_modulation(np.full(12, math.nan), np.zeros(12))


def test_steered_controller_takes_over_and_gives_back_on_an_all_zero_command():
    ctrl = LocomotionController(mapping="sim_tuned", gait="walk", frequency_hz=1.8)
    sc = SteeredController(ctrl, Steering(CONFIG, {"walk": toy_map()}, PROFILE))
    out = sc.drive(0.005, 0.35, 0.0, None)
    assert sc.active and ctrl.frequency_hz == pytest.approx(out.frequency_hz) and out.frequency_hz > 2.0
    assert out.stride == 1.0
    assert sc.drive(0.005, 0.0, 0.0, None) is None
    assert not sc.active and not ctrl.running and ctrl.frequency_hz == 1.8
    sc.drive(0.005, 0.0, 0.15, None)   # turning in place starts it again
    assert ctrl.running and sc.last.differential == pytest.approx(0.15 / toy_map().yaw_gain(0.0))
    ctrl.set_gait("pace")
    with pytest.raises(CpgConfigError, match="pace"):
        sc.check((0.1, 0.0, 0.0), (0.0, 0.0, 0.0))


def test_a_gait_may_set_its_own_heading_loop_gains_and_the_loop_uses_the_gait_in_force(tmp_path):
    import yaml
    from cpg_core.config import find_config, load_yaml
    data = load_yaml(find_config("steering.yaml"))
    data["gaits"]["walk"].pop("heading", None)
    data["gaits"]["trot"]["heading"] = {"kp_per_s": 0.5, "kd": 2.0}
    data["speed_map"] = str(find_config("steering.yaml").parent / data["speed_map"])
    path = tmp_path / "steering.yaml"
    path.write_text(yaml.safe_dump(data))
    cfg = load_steering_config(path)
    assert cfg.for_gait("walk").heading is None
    trot = cfg.for_gait("trot").heading
    assert (trot.kp_per_s, trot.kd, trot.ki_per_s2, trot.filter_s) == (0.5, 2.0, cfg.heading.ki_per_s2,
                                                                        cfg.heading.filter_s)
    maps = {"walk": toy_map("walk"), "trot": toy_map("trot")}
    steering = Steering(cfg, maps, PROFILE)
    for gait, gains in (("walk", cfg.heading), ("trot", trot)):
        steering.reset()
        steering.update(0.005, gait, 0.25, 0.0, YawFeedback(0.0, 0.0))
        assert steering.heading.gains == gains
    data["gaits"]["trot"]["heading"] = {"filter_s": 0.2}
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(CpgConfigError, match=r"gaits\.trot\.heading.*kp_per_s"):
        load_steering_config(path)


def test_a_turn_weight_may_be_a_schedule_over_the_gait_frequency(tmp_path):
    import yaml
    from cpg_core.config import find_config, load_yaml
    trot = CONFIG.for_gait("trot")   # shipped: the knees join the turn from 2 Hz on
    assert trot.turn_weights_at(1.5)["j3"] == 0.0 and trot.turn_weights_at(2.5)["j3"] == 1.0
    assert trot.turn_weights_at(1.925)["j3"] == pytest.approx(0.5) and trot.turn_weights_at(1.0)["j1"] == 1.0
    slow, fast = (swing_coefficients(PROFILE, trot, 1.0, 0.2, (0.1, 1.9), f)[0] for f in (1.5, 2.5))
    knees = [k for k, j in enumerate(PROFILE.joints) if j.role == "j3"]
    assert np.all(slow[knees] == 1.0) and not np.any(fast[knees] == 1.0)   # the knees turn only when fast
    data = load_yaml(find_config("steering.yaml"))
    data["speed_map"] = str(find_config("steering.yaml").parent / data["speed_map"])
    data["gaits"]["trot"]["turn_weights"] = {"j1": 1.0, "j3": {"frequency_hz": [2.0, 1.5], "values": [0, 1]}}
    path = tmp_path / "steering.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(CpgConfigError, match=r"gaits\.trot\.turn_weights\.j3\.frequency_hz"):
        load_steering_config(path)


def test_a_mapping_may_override_a_gaits_path_and_ranges_and_sim_speed_map_measured_that_path(tmp_path):
    import yaml
    from cpg_core.config import find_config, load_yaml
    feet = load_steering_config(mapping="sim_feet")
    for other in (CONFIG, load_steering_config(mapping="sim_gaits")):    # no override: the gait's own values
        assert other.for_gait("walk").path == CONFIG.for_gait("walk").path
        assert other.for_gait("walk").coefficient_range == (0.5, 1.6)
    walk = feet.for_gait("walk")
    assert walk.path != CONFIG.for_gait("walk").path and walk.coefficient_range == (0.3, 1.0)
    trot = feet.for_gait("trot")                # its path and heading gains: the rest is the gait's own
    assert trot.path != CONFIG.for_gait("trot").path
    assert trot.coefficient_range == CONFIG.for_gait("trot").coefficient_range
    assert (trot.heading.kp_per_s, trot.heading.kd) == (2.5, 1.5) != (CONFIG.for_gait("trot").heading.kp_per_s,
                                                                      CONFIG.for_gait("trot").heading.kd)
    assert trot.heading.filter_s == CONFIG.heading.filter_s    # the filter window stays global
    shipped = load_yaml("speed_map_sim_feet.yaml")["gaits"]
    for name, gait in (("walk", walk), ("trot", trot)):   # the shipped map measured that path, point by point
        assert [(p["frequency_hz"], p["stride"]) for p in shipped[name]["path"]] == list(gait.path)
    data = load_yaml(find_config("steering.yaml"))
    data["speed_map"] = str(find_config("steering.yaml").parent / data["speed_map"])
    path = tmp_path / "steering.yaml"
    for bad, match in (({"sim_feet": {"path": [[2.0, 0.8, 1.0]]}}, r"gaits\.walk\.path.*\[frequency Hz, stride\]"),
                       ({"sim_feet": {"turn_weights": {"j1": 1.0}}}, r"gaits\.walk\.mappings\.sim_feet.*path")):
        data["gaits"]["walk"]["mappings"] = bad
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(CpgConfigError, match=match):
            load_steering_config(path, mapping="sim_feet")
