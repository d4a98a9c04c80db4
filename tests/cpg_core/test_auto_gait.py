"""`gait: auto` without ROS: cpg_core.auto_gait picks walk or trot by the commanded speed (issue 10's option)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController, load_robot_profile
from cpg_core.auto_gait import AutoGait, AutoGaitConfig, auto_gait_config
from cpg_core.steering import GaitSpeedMap, SteeredController, Steering, load_speed_map, load_steering_config

PROFILE = load_robot_profile("aibo_ers7")
RANGES = {"walk": (0.05, 0.20), "trot": (0.09, 0.31)}   # sim_feet's measured ranges before its fast knots, rounded
CONFIG = AutoGaitConfig(("walk", "trot"), hysteresis_mps=0.03, min_dwell_s=1.0)


def line_map(gait: str, lo: float, hi: float) -> GaitSpeedMap:
    a = np.array
    return GaitSpeedMap(gait, a([1.5, 2.5]), a([0.6, 1.0]), a([lo, hi]), a([1.0, 1.0]))


def test_a_speed_goes_to_the_first_gait_that_can_make_it_and_the_gait_in_force_keeps_a_margin():
    auto = AutoGait(CONFIG, RANGES)
    assert auto.preferred(0.10, "trot") == "walk"     # both can: the slower gait of the order
    assert auto.preferred(0.25, "walk") == "trot"     # beyond the walk's range and its margin
    assert auto.preferred(0.22, "walk") == "walk"     # the walk in force keeps 0.03 m/s beyond its top
    assert auto.preferred(0.22, "trot") == "trot"     # ...but a trot is not sent back to it
    assert auto.preferred(0.16, "trot") == "walk"
    assert auto.preferred(0.90, "walk") == "trot"     # beyond every range: the gait that reaches furthest
    assert auto.preferred(0.01, "trot") == "walk"     # below every range: the one that goes slowest
    assert auto.preferred(0.20, "trot") == "walk"     # a range's top edge is inside it
    gap = AutoGait(CONFIG, {"walk": (0.05, 0.20), "trot": (0.30, 0.40)})
    assert gap.preferred(0.27, "walk") == "trot" and gap.preferred(0.24, "trot") == "walk"   # the nearer range


def test_the_margin_widens_only_the_gait_in_force():
    # three gaits; beyond the trot's top by less than the margin, nearer the bound's range than the trot's
    auto = AutoGait(AutoGaitConfig(("walk", "trot", "bound"), 0.1, 1.0),
                    {"walk": (0.0, 0.1), "trot": (0.3, 0.4), "bound": (0.45, 0.6)})
    assert auto.preferred(0.44, "walk") == "bound"    # the trot, not in force, gets no margin: the nearer range
    assert auto.preferred(0.44, "trot") == "trot"     # in force, it keeps 0.1 m/s beyond its top


def test_where_the_slower_gait_cannot_go_slow_the_faster_one_serves_below_it():
    # sim_tuned's measured ranges: its walk only makes 0.22-0.30 m/s, its trot 0.10-0.38
    auto = AutoGait(CONFIG, {"walk": (0.22, 0.30), "trot": (0.10, 0.38)})
    assert auto.preferred(0.22, "trot") == "walk"     # the range's own edge is inside it
    assert auto.preferred(0.20, "trot") == "trot"
    assert auto.preferred(0.20, "walk") == "walk"     # the walk in force keeps 0.03 m/s below its range too
    assert auto.preferred(0.18, "walk") == "trot"
    assert auto.preferred(0.05, "walk") == "trot"     # below every range: the gait that goes slowest


def test_a_switch_waits_for_the_dwell_time_and_a_stop_or_a_turn_on_the_spot_keeps_the_gait():
    auto = AutoGait(CONFIG, RANGES)
    assert auto.choose(0.01, 0.3, "walk") == "trot"   # the first switch of a drive goes at once
    held = [auto.choose(0.01, 0.1, "trot") for _ in range(99)]
    assert set(held) == {"trot"}                      # 0.99 s after the switch: not yet
    assert auto.choose(0.01, 0.1, "trot") == "walk"   # 1.0 s
    auto.reset()
    assert auto.choose(0.25, 0.3, "walk") == "trot"
    assert [auto.choose(0.25, 0.1, "trot") for _ in range(4)] == ["trot"] * 3 + ["walk"]   # at 1.0 s exactly
    auto.reset()
    assert auto.choose(0.01, -0.3, "walk") == "trot"  # a speed's size picks the gait, whatever its sign
    auto.reset()
    assert auto.choose(0.01, 0.0, "trot") == "trot"   # zero speed: the gait in force
    assert auto.choose(0.01, 0.0, "pace") == "walk"   # a gait outside the order is left at once


def test_auto_gait_config_names_what_is_wrong():
    steerable = ["walk", "trot"]
    assert auto_gait_config("auto_gait", None, steerable) is None
    good = {"order": ["walk", "trot"], "hysteresis_mps": 0.03, "min_dwell_s": 2.0}
    assert auto_gait_config("auto_gait", good, steerable) == AutoGaitConfig(("walk", "trot"), 0.03, 2.0)
    assert auto_gait_config("auto_gait", {**good, "min_dwell_s": 0.5}, steerable).min_dwell_s == 0.5
    edges = auto_gait_config("auto_gait", {**good, "hysteresis_mps": 1.0, "min_dwell_s": 60.0}, steerable)
    assert (edges.hysteresis_mps, edges.min_dwell_s) == (1.0, 60.0)   # the allowed ranges' own ends
    with pytest.raises(dataclasses.FrozenInstanceError):
        edges.min_dwell_s = 1.0   # a controller's config does not change under it
    three = auto_gait_config("auto_gait", {**good, "order": ["walk", "trot", "pace"]}, steerable + ["pace"])
    assert three.order == ("walk", "trot", "pace")
    for bad, match in (({**good, "order": ["walk", "gallop"]}, r"auto_gait\.order.*gallop.*among \['walk', 'trot'\]"),
                       ({**good, "order": ["walk"]}, r"two or more"),
                       ({**good, "order": ["walk", "walk"]}, r"two or more different"),
                       ({**good, "spare": 1}, r"auto_gait.*keys"),
                       ({**good, "hysteresis_mps": 1.5}, r"auto_gait\.hysteresis_mps.*1\.5"),
                       ({**good, "hysteresis_mps": -0.1}, r"auto_gait\.hysteresis_mps.*-0\.1"),
                       ({**good, "min_dwell_s": 61.0}, r"auto_gait\.min_dwell_s.*61"),
                       ({**good, "min_dwell_s": -0.5}, r"auto_gait\.min_dwell_s.*-0\.5"),
                       ({"order": ["walk", "trot"]}, r"auto_gait.*keys")):
        with pytest.raises(CpgConfigError, match=match):
            auto_gait_config("auto_gait", bad, steerable)
    with pytest.raises(CpgConfigError, match=r"speed map.*trot"):
        AutoGait(CONFIG, {"walk": (0.05, 0.2)})


def test_a_drive_in_auto_switches_the_controller_through_a_transition_and_plans_in_the_new_gait():
    ctrl = LocomotionController(mapping="sim_feet", gait="walk")
    steering = Steering(load_steering_config(mapping="sim_feet"),
                        {"walk": line_map("walk", 0.05, 0.20), "trot": line_map("trot", 0.09, 0.31)}, PROFILE)
    sc = SteeredController(ctrl, steering)
    sc.set_auto_gait(True)
    for _ in range(10):
        sc.drive(0.01, 0.12, 0.0, None)
    assert ctrl.gait == "walk" and not ctrl.transition_in_progress
    sc.drive(0.01, 0.30, 0.0, None)
    assert ctrl.gait == "trot" and ctrl.transition_in_progress
    assert sc.last.frequency_hz == pytest.approx(1.5 + (0.30 - 0.09) / (0.31 - 0.09))   # trot's plan
    sc.set_auto_gait(False)
    sc.drive(0.01, 0.12, 0.0, None)
    assert ctrl.gait == "trot"   # off: the gait stays whatever the speed


def test_auto_is_refused_with_the_reason_when_it_cannot_work():
    ctrl = LocomotionController(mapping="sim_feet", gait="walk")
    only_walk = SteeredController(ctrl, Steering(load_steering_config(mapping="sim_feet"),
                                                 {"walk": line_map("walk", 0.05, 0.20)}, PROFILE))
    with pytest.raises(CpgConfigError, match=r"gait.*'auto'.*speed map.*trot"):
        only_walk.set_auto_gait(True)
    assert not only_walk.auto_gait


def test_the_shipped_steering_offers_auto_over_the_measured_speed_maps():
    cfg = load_steering_config(mapping="sim_feet")
    assert cfg.auto_gait.order == ("walk", "trot")
    steering = Steering(cfg, load_speed_map("sim_feet", cfg), PROFILE)
    walk_lo, walk_hi = steering.auto.ranges["walk"]
    assert walk_hi < steering.auto.ranges["trot"][1]   # the trot is the faster one, or auto had no point
    assert steering.auto.preferred(walk_lo, "trot") == "walk"
    assert steering.auto.preferred(walk_hi + 2 * cfg.auto_gait.hysteresis_mps, "walk") == "trot"
