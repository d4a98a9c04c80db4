"""Gait transitions by moving the phase-difference set point; perturbation recovery (paper Figs. 5, 6)."""
import dataclasses
import itertools
import math

import numpy as np
import pytest

from cpg_core import BodyGaitNetwork, CpgConfigError, LocomotionController, TransitionSettings, load_gait_table
from cpg_core.transitions import PatternTransition, PatternTree

GAITS = load_gait_table()
PAIRS = list(itertools.permutations(GAITS.names, 2))
BODY_CYCLE = 2 * math.pi / 10.0      # paper body network: w = 10 rad/s
DT = 1e-3


def _switch_time(net, target, limit=3.0):
    """Seconds until the switch to ``target`` completes (body error < 0.05 and set point arrived)."""
    net.set_gait(target)
    t, prev = 0.0, np.unwrap(net.network.theta.copy())
    max_phase_step = 0.0
    while net.in_progress and t < limit:
        net.step(DT)
        t += DT
        cur = net.network.theta
        dphase = np.abs((cur - prev + math.pi) % (2 * math.pi) - math.pi)
        max_phase_step = max(max_phase_step, float(dphase.max()))
        prev = cur.copy()
    return t, max_phase_step


@pytest.mark.parametrize("old,new", PAIRS)
def test_body_switch_completes_within_one_cycle_from_exactly_the_old_gait(old, new):
    net = BodyGaitNetwork(gait=old)          # starts EXACTLY on the old pattern (no asymmetry to escape on)
    assert net.error() < 1e-12
    t, max_step = _switch_time(net, new)
    assert t < BODY_CYCLE, f"{old}->{new} took {t:.3f} s"
    assert net.error() < 0.05
    # Phases continuous: no step moves a phase by more than a few times w*dt.
    assert max_step < 5 * 10.0 * DT


def test_instant_matrix_swap_stalls_on_the_saddle():
    """Why the set point moves: swapping trot's matrix for pace's leaves an exact trot stuck (a saddle)."""
    instant = TransitionSettings(duration_s=0.0, feed_forward=False)
    net = BodyGaitNetwork(gait="trot", transition=instant)
    net.set_gait("pace")
    for _ in range(2000):
        net.step(DT)
    assert net.error() > 3.0                  # still trotting after 2 s


def test_switch_started_mid_transition_still_completes():
    net = BodyGaitNetwork(gait="trot")
    net.set_gait("pace")
    for _ in range(120):
        net.step(DT)
    t, _ = _switch_time(net, "bound")
    assert t < BODY_CYCLE and net.error() < 0.05


def test_body_perturbation_recovers_within_one_cycle():
    net = BodyGaitNetwork(gait="walk")
    for _ in range(300):
        net.step(DT)
    net.perturb(0, 0.1)                       # LF held for 0.1 s, as in paper Fig. 5
    held = net.network.theta[0]
    for _ in range(100):
        net.step(DT)
    assert net.network.theta[0] == held
    assert net.error() > 0.5                  # it really fell behind
    t = 0.0
    while net.error() >= 0.05 and t < 2.0:
        net.step(DT)
        t += DT
    assert t < BODY_CYCLE
    _assert_sustained_lock(lambda: (net.step(DT), net.error())[1], BODY_CYCLE, DT)
    assert net.network.theta[0] != held       # the hold was released: LF runs again


def _assert_sustained_lock(step_error, cycle_s, dt):
    """Locked for two more cycles: the error stays below 0.05 at every step (not one dip as others sweep by)."""
    worst = max(step_error() for _ in range(int(2 * cycle_s / dt)))
    assert worst < 0.05, f"the lock did not hold: error up to {worst:.3f}"


def _controller_switch(ctrl, new, dt=0.002):
    ctrl.set_gait(new)
    cycle = 1.0 / ctrl.frequency_hz
    prev = ctrl.targets
    t, max_jump, max_vel_err = 0.0, 0.0, 0.0
    while ctrl.transition_in_progress and t < 3.0:
        cur = ctrl.step(dt)
        t += dt
        max_jump = max(max_jump, float(np.max(np.abs(cur.positions - prev.positions))))
        # The analytic velocity integrates to the position change (trapezoid), also during the blend.
        est = 0.5 * (cur.velocities + prev.velocities) * dt
        max_vel_err = max(max_vel_err, float(np.max(np.abs(cur.positions - prev.positions - est))))
        prev = cur
    return t, cycle, max_jump, max_vel_err


@pytest.mark.parametrize("old,new", PAIRS)
def test_controller_switch_completes_within_one_cycle_and_stays_continuous(old, new):
    # the transition itself, before the slew limit; sim_gaits has per-gait overrides for every gait, so the blend
    # between two gaits' mappings (and its velocity term) is exercised
    ctrl = LocomotionController(gait=old, limit_velocity=False, mapping="sim_gaits")
    ctrl.step(0.002)
    t, cycle, max_jump, vel_err = _controller_switch(ctrl, new)
    assert t < cycle, f"{old}->{new} took {t:.3f} s"
    st = ctrl.state()
    assert st.gait == new and not st.transition_in_progress
    # every oscillator (J2, J3 too) is on the new pattern
    assert ctrl.scheduler.error(np.arange(12)) < 0.05
    # rad per 2 ms step: continuous outputs (sim_gaits' fastest joints move ~0.04 rad a step while walking; an
    # unblended switch of centres jumps by tenths of a radian)
    assert max_jump < 0.06
    assert vel_err < 5e-4


def test_controller_perturbation_recovers_within_one_cycle():
    ctrl = LocomotionController(gait="walk")
    for _ in range(100):
        ctrl.step(0.005)
    ctrl.perturb(0, 0.1)
    for _ in range(20):
        ctrl.step(0.005)
    assert ctrl.scheduler.error() > 0.5
    t = 0.0
    while ctrl.scheduler.error() >= 0.05 and t < 2.0:
        ctrl.step(0.005)
        t += 0.005
    assert t < 1.0 / ctrl.frequency_hz
    lf = ctrl.state().phases[0]
    _assert_sustained_lock(lambda: (ctrl.step(0.005), ctrl.scheduler.error())[1], 1.0 / ctrl.frequency_hz, 0.005)
    assert ctrl.state().phases[0] != lf       # the hold was released


@pytest.mark.parametrize("name", ["linear", "smoothstep", "cosine"])
def test_every_blend_profile_reports_its_own_rate(name):
    """s(x) goes 0 -> 1 and ds/dx is its derivative: the rate feeds the frequency shift and the joint velocities."""
    from cpg_core.transitions import PROFILES
    f = PROFILES[name]
    assert f(0.0)[0] == pytest.approx(0.0) and f(1.0)[0] == pytest.approx(1.0)
    h = 1e-6
    for x in np.linspace(0.05, 0.95, 19):
        numeric = (f(x + h)[0] - f(x - h)[0]) / (2 * h)
        assert f(x)[1] == pytest.approx(numeric, rel=1e-6, abs=1e-9), (name, x)


def test_a_frequency_change_during_a_switch_keeps_the_pattern_feed_forward():
    """The set point's rate is fed forward into each oscillator's frequency; a frequency command that arrives
    mid-switch must keep that term (and drop it once the switch is over)."""
    c = LocomotionController(mapping="sim_gaits", gait="walk")
    for _ in range(40):
        c.step(0.005)
    c.set_gait("trot")
    c.step(0.005)
    sched = c.scheduler
    assert sched.transition is not None and sched.blend_rate > 0
    sched.set_base_omega(2 * math.pi * 2.5)
    expected = sched.base_omega + sched.transition.shift * sched.blend_rate
    assert np.ptp(expected) > 0.1                       # the feed-forward differs from oscillator to oscillator
    np.testing.assert_allclose(c.network.omega, expected, rtol=1e-12)
    while c.transition_in_progress:
        c.step(0.005)
    sched.set_base_omega(2 * math.pi * 2.0)
    np.testing.assert_allclose(c.network.omega, 2 * math.pi * 2.0, rtol=1e-12)


def test_transition_settings_name_what_is_wrong():
    assert TransitionSettings.from_dict(None) == TransitionSettings()
    edges = TransitionSettings.from_dict({"duration_s": 0.0, "tolerance_rad": 0.0, "tie_tolerance_rad": 1.2,
                                          "profile": "linear", "feed_forward": False})
    assert (edges.duration_s, edges.tie_tolerance_rad, edges.profile) == (0.0, 1.2, "linear")
    for bad, match in (({"duration": 0.2}, r"transition.*\['duration'\].*only the keys"),
                       ({"duration_s": -0.5}, r"transition\.duration_s = -0\.5"),
                       ({"tolerance_rad": -0.5}, r"transition\.tolerance_rad = -0\.5"),
                       ({"tie_tolerance_rad": -0.5}, r"transition\.tie_tolerance_rad = -0\.5"),
                       ({"duration_s": math.nan}, r"transition\.duration_s = nan"),
                       ({"tie_tolerance_rad": math.pi / 2}, r"transition\.tie_tolerance_rad.*< pi/2"),
                       ({"tie_tolerance_rad": 2.0}, r"transition\.tie_tolerance_rad.*< pi/2"),
                       ({"feed_forward": 1}, r"transition\.feed_forward.*true or false"),
                       ({"profile": "jerky"}, r"transition\.profile.*'jerky'.*\['cosine', 'linear', 'smoothstep'\]")):
        with pytest.raises(CpgConfigError, match=match):
            TransitionSettings.from_dict(bad)
    with pytest.raises(dataclasses.FrozenInstanceError):
        edges.duration_s = 1.0   # validated once: it cannot change afterwards


def test_a_switch_starts_from_the_old_pattern_not_the_new_one():
    net = BodyGaitNetwork()
    old = net.scheduler.pattern.copy()
    net.set_gait("pace")
    assert net.scheduler.blend == 0.0 and net.scheduler.blend_rate == 0.0   # smoothstep: at rest at s = 0
    def apart(a, b):   # largest phase difference, modulo a cycle
        return float(np.abs(np.angle(np.exp(1j * (np.asarray(a) - b)))).max())
    assert apart(net.scheduler.pattern, old) < 1e-9      # the set point starts where the walk is
    assert apart(net.scheduler.target, old) > 1.0        # and has all the way to the pace to go


def test_a_switch_is_in_progress_until_the_oscillators_lock_even_after_the_set_point_arrived():
    net = BodyGaitNetwork(transition=TransitionSettings(duration_s=0.0))   # the set point jumps at once
    net.set_gait("pace")
    net.step(DT)                                  # the set point arrives on the first step
    assert not net.scheduler.moving and net.error() > 0.05
    assert net.in_progress                        # the oscillators have not followed yet
    for _ in range(3000):
        net.step(DT)
    assert net.error() < 0.05 and not net.in_progress


def test_a_pattern_of_the_wrong_length_is_refused():
    net = BodyGaitNetwork()
    for bad in (np.zeros(3), np.zeros(5), np.zeros((4, 1)), [0.0, 1.0, math.nan, 0.0]):
        with pytest.raises(CpgConfigError, match=r"(?s)pattern.*4 finite phases"):
            net.scheduler.switch(bad)


def test_a_scheduler_with_no_switch_is_at_the_end_of_one():
    net = BodyGaitNetwork()
    assert (net.scheduler.blend, net.scheduler.blend_rate, net.scheduler.moving) == (1.0, 0.0, False)


def test_a_switch_starts_from_the_measured_phases_when_they_are_off_the_pattern():
    net = BodyGaitNetwork()
    off = np.array([0.0, 2.0, 4.0, 1.0])            # a perturbed network, far from the walk
    net.network.set_state(theta=off)
    net.set_gait("trot")
    tree = net.scheduler.tree
    np.testing.assert_allclose(tree.coordinates(net.scheduler.pattern), tree.coordinates(off), atol=1e-12)


def test_a_half_cycle_move_goes_forward():
    tree = PatternTree([0, 0])
    move = PatternTransition(tree, np.array([0.0, 0.0]), np.array([0.0, math.pi]), TransitionSettings())
    pattern, _, _ = move.at(0.1)                     # half-way (smoothstep): a quarter cycle, ahead
    assert pattern[1] - pattern[0] == pytest.approx(math.pi / 2)
    back = PatternTransition(tree, np.array([0.0, 0.0]), np.array([0.0, -math.pi + 0.05]), TransitionSettings())
    assert back.at(0.1)[0][1] - back.at(0.1)[0][0] == pytest.approx((math.pi + 0.05) / 2)   # within the tie band


@pytest.mark.parametrize("parents,reason", [([1, 0], "exactly one root"), ([0, 1, 2], "exactly one root"),
                                            ([0, -1], "indices in range"), ([0, 2], "indices in range"),
                                            ([0, 3], "indices in range"),
                                            ([0, 2, 1], "a tree")])
def test_a_pattern_tree_needs_one_root_and_parents_in_range(parents, reason):
    with pytest.raises(CpgConfigError, match=rf"pattern parents.*{reason}"):
        PatternTree(parents)


def test_a_tree_rooted_anywhere_gives_back_the_pattern_it_was_given():
    tree = PatternTree([2, 2, 2, 1])                 # root 2; leg 3 hangs off leg 1
    pattern = np.array([0.5, -1.0, 0.0, 2.5])
    back = tree.phases(tree.coordinates(pattern))    # the root at 0, the others modulo a cycle
    np.testing.assert_allclose(np.angle(np.exp(1j * (back - pattern))), 0.0, atol=1e-12)


def test_the_set_point_arrives_exactly_at_the_target_and_on_time():
    exact = BodyGaitNetwork(transition=TransitionSettings(duration_s=0.01))
    exact.set_gait("trot")
    exact.step(0.005)
    exact.step(0.005)                                # elapsed == duration: arrived
    assert not exact.scheduler.moving
    np.testing.assert_array_equal(exact.scheduler.pattern, exact.scheduler.target)
    uneven = BodyGaitNetwork(transition=TransitionSettings(duration_s=0.2))
    uneven.set_gait("bound")
    while uneven.scheduler.moving:
        uneven.step(0.003)                           # the last step overshoots the duration
    np.testing.assert_array_equal(uneven.scheduler.pattern, uneven.scheduler.target)
    assert (uneven.scheduler.blend, uneven.scheduler.blend_rate) == (1.0, 0.0)


def test_the_set_point_moves_at_once_only_between_transitions():
    net = BodyGaitNetwork()
    moved = net.scheduler.pattern + np.array([0.0, 0.1, -0.1, 0.05])
    net.scheduler.move_set_point(moved)
    np.testing.assert_array_equal(net.scheduler.target, moved)
    net.set_gait("trot")
    with pytest.raises(CpgConfigError, match=r"move_set_point.*during a transition"):
        net.scheduler.move_set_point(moved)


def test_without_feed_forward_a_switch_leaves_the_frequencies_alone():
    net = BodyGaitNetwork(transition=TransitionSettings(feed_forward=False))
    base = net.network.omega.copy()
    net.set_gait("bound")
    for _ in range(50):                              # inside the 0.2 s transition
        net.step(DT)
        np.testing.assert_array_equal(net.network.omega, base)
    assert net.scheduler.moving


def test_a_batch_of_body_networks_switches_together():
    rng = np.random.default_rng(3)
    net = BodyGaitNetwork(batch=3, theta0=rng.uniform(0, 2 * math.pi, (3, 4)))
    for _ in range(1500):
        net.step(DT)
    net.set_gait("trot")
    for _ in range(2000):
        net.step(DT)
    err = np.asarray(net.error())
    assert err.shape == (3,) and np.all(err < 0.05), err
