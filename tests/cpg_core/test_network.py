"""The oscillator network (paper eqs. 1-3) against closed forms and invariants."""
import math

import numpy as np
import pytest

from cpg_core import (CpgConfigError, OscillatorNetwork, body_network, load_gait_table, load_network_config,
                      pattern_error)

GAITS = load_gait_table()
BODY = load_network_config().body
PAPER = dict(omega=10.0, coupling=4.0, amplitude=2.0)


def test_paper_body_parameters_are_the_config_defaults():
    assert (BODY.omega, BODY.coupling, BODY.amplitude, BODY.damping) == (10.0, 4.0, 2.0, 1.5)


@pytest.mark.parametrize("gait", GAITS.names)
def test_locks_from_random_phases_within_one_second(gait):
    g = GAITS[gait]
    rng = np.random.default_rng(20240 + len(gait))
    starts = rng.uniform(0.0, 2 * math.pi, size=(1000, 4))
    net = body_network(g, BODY, batch=1000, theta0=starts)
    dt = 2e-3
    for _ in range(500):
        net.step(dt)
    err_1s = pattern_error(net.theta, g.pattern)
    for _ in range(250):
        net.step(dt)
    err_15s = pattern_error(net.theta, g.pattern)
    assert np.mean(err_1s < 0.05) >= 0.99
    assert np.all(err_15s < 0.05)


@pytest.mark.parametrize("gait", GAITS.names)
def test_linearisation_eigenvalues(gait):
    g = GAITS[gait]
    net = body_network(g, BODY)
    theta0 = np.mod(g.pattern, 2 * math.pi)
    h = 1e-6
    jac = np.zeros((4, 4))
    for k in range(4):
        cols = []
        for sign in (+1, -1):
            th = theta0.copy()
            th[k] += sign * h
            net.set_state(th)
            cols.append(net.derivatives()[0])
        jac[:, k] = (cols[0] - cols[1]) / (2 * h)
    eig = np.sort(np.linalg.eigvals(jac).real)
    assert np.allclose(np.linalg.eigvals(jac).imag, 0.0, atol=1e-6)
    np.testing.assert_allclose(eig, [-16.0, -16.0, -16.0, 0.0], atol=1e-6)


@pytest.mark.parametrize("dw", [1.0, 4.0, 8.0])
def test_detuning_leaves_asin_error(dw):
    g = GAITS["walk"]
    net = body_network(g, BODY)
    net.set_omega([BODY.omega + dw, BODY.omega, BODY.omega, BODY.omega])
    net.run(3.0, 1e-3)
    u = net.theta - g.pattern
    d = (u[0] - u[1] + math.pi) % (2 * math.pi) - math.pi
    expected = math.asin(dw / 16.0)
    assert abs(d - expected) <= 0.05 * expected
    assert pattern_error(net.theta, g.pattern) == pytest.approx(expected, rel=0.05)


def _amplitude_step(damping):
    net = OscillatorNetwork([10.0], 0.0, [[0.0]], amplitude=1.0, mu=5.0, damping=damping, r0=0.0)
    peak = 0.0
    for _ in range(4000):
        net.step(1e-3)
        peak = max(peak, float(net.r[0]))
    return peak, float(net.r[0])


def test_amplitude_step_overshoot_paper_damping():
    peak, final = _amplitude_step(1.5)
    assert (peak - 1.0) * 100 == pytest.approx(2.8, abs=0.3)
    assert final == pytest.approx(1.0, abs=1e-6)


def test_amplitude_step_critical_damping_has_no_overshoot():
    peak, final = _amplitude_step(2.0)
    assert peak <= 1.0 + 1e-9
    assert final == pytest.approx(1.0, abs=1e-5)


def test_batch_equals_single_networks():
    g = GAITS["trot"]
    rng = np.random.default_rng(7)
    theta0 = rng.uniform(0, 2 * math.pi, size=(16, 4))
    r0 = rng.uniform(0.5, 3.0, size=(16, 4))
    batch = body_network(g, BODY, batch=16, theta0=theta0)
    batch.set_state(theta0, r0)
    singles = []
    for b in range(16):
        s = body_network(g, BODY, theta0=theta0[b])
        s.set_state(theta0[b], r0[b])
        singles.append(s)
    for k in range(500):
        dt = 1e-3 * (1 + (k % 3))          # variable dt
        batch.step(dt)
        for s in singles:
            s.step(dt)
    th = np.array([s.theta for s in singles])
    r = np.array([s.r for s in singles])
    diff = np.abs((batch.theta - th + math.pi) % (2 * math.pi) - math.pi)
    assert np.max(diff) <= 1e-12 and np.max(np.abs(batch.r - r)) <= 1e-12


@pytest.mark.parametrize("method,order", [("rk4", 4), ("euler", 1), ("midpoint", 2)])
def test_integrator_convergence_order(method, order):
    g = GAITS["walk"]
    theta0 = np.array([0.0, 2.0, 4.0, 1.0])

    def run(dt, m):
        net = body_network(g, BODY, method=m, theta0=theta0)
        net.set_state(theta0, r=1.0)
        net.run(0.4, dt)
        return np.unwrap(net.theta), net.r.copy()

    ref_th, ref_r = run(1e-4, "rk4")
    errs = []
    for dt in (0.02, 0.01):
        th, r = run(dt, method)
        errs.append(max(np.max(np.abs((th - ref_th + math.pi) % (2 * math.pi) - math.pi)),
                        np.max(np.abs(r - ref_r))))
    observed = math.log2(errs[0] / errs[1])
    assert observed == pytest.approx(order, abs=0.35)


def test_phases_stay_bounded_and_locked_over_an_hour():
    g = GAITS["walk"]
    net = body_network(g, BODY)
    net.set_omega(12.6)
    dt = 0.1                                  # RK4 stays stable (|lambda dt| = 1.6 < 2.78)
    for _ in range(int(3600 / dt)):
        net.step(dt)
    assert net.t == pytest.approx(3600.0)
    assert np.all((net.theta >= 0.0) & (net.theta <= 2 * math.pi))
    assert np.all(pattern_error(net.theta, g.pattern) < 1e-6)


def test_variable_dt_is_accepted_and_consistent():
    g = GAITS["walk"]
    a, b = body_network(g, BODY), body_network(g, BODY)
    for _ in range(100):
        a.step(0.004)
    for k in range(100):
        b.step(0.003 if k % 2 else 0.005)
    assert a.t == pytest.approx(b.t)
    assert np.max(np.abs(a.theta - b.theta)) < 1e-6


def test_output_equation_three():
    net = OscillatorNetwork([1.0, 1.0], 0.0, np.zeros((2, 2)), amplitude=2.0, theta0=[0.0, math.pi / 2])
    np.testing.assert_allclose(net.output(), [2.0, 4.0])


@pytest.mark.parametrize("kwargs,parameter", [
    (dict(omega=[10.0, float("nan"), 10.0, 10.0]), "omega"),
    (dict(mu=-1.0), "mu"),
    (dict(mu=0.0), "mu"),
    (dict(amplitude=-2.0), "amplitude R"),
    (dict(coupling=np.ones((3, 3))), "coupling lambda"),
    (dict(coupling=-1.0), "coupling lambda"),
    (dict(phase_offsets=np.zeros((4, 5))), "phase offsets dphi"),
    (dict(phase_offsets=np.full((4, 4), np.inf)), "phase offsets dphi"),
    (dict(damping=-0.5), "damping"),
    (dict(method="rk45"), "integration method"),
])
def test_bad_parameters_raise_naming_the_parameter(kwargs, parameter):
    params = dict(omega=[10.0] * 4, coupling=4.0, phase_offsets=np.zeros((4, 4)), amplitude=2.0, mu=1.0)
    params.update(kwargs)
    with pytest.raises(CpgConfigError) as exc:
        OscillatorNetwork(**params)
    assert exc.value.parameter == parameter
    assert parameter in str(exc.value) and "expected" in str(exc.value)


def test_rejected_setter_leaves_parameters_unchanged():
    net = body_network(GAITS["walk"], BODY)
    before = net.omega.copy()
    with pytest.raises(CpgConfigError, match="omega"):
        net.set_omega([1.0, 2.0])
    with pytest.raises(CpgConfigError, match=r"shape \(2, 2\)"):
        net.set_coupling(np.zeros((2, 2)))
    np.testing.assert_array_equal(net.omega, before)


def test_hold_freezes_an_oscillator():
    net = body_network(GAITS["walk"], BODY)
    net.run(0.2, 1e-3)
    net.hold([True, False, False, False])
    th0 = net.theta.copy()
    net.run(0.1, 1e-3)
    assert net.theta[0] == th0[0] and net.theta[1] != th0[1]


@pytest.mark.parametrize("duration,dt,parameter", [(1.0, 0.0, "dt"), (1.0, float("nan"), "dt"), (1.0, -1e-3, "dt"),
                                                   (-1.0, 1e-3, "duration"), (float("inf"), 1e-3, "duration")])
def test_bad_run_arguments_raise(duration, dt, parameter):
    net = body_network(GAITS["walk"], BODY)
    with pytest.raises(CpgConfigError) as exc:
        net.run(duration, dt)
    assert exc.value.parameter == parameter and net.t == 0.0


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_uncoupled_oscillators_turn_at_their_own_frequencies_for_any_size(n):
    # odd sizes too: the frequencies sit on the diagonal of the kernel's matrix
    omega = np.arange(1.0, n + 1.0)
    net = OscillatorNetwork(omega, 0.0, np.zeros((n, n)))
    net.run(1.0, 1e-3)
    net.set_omega(2.0 * omega)   # the setter writes the same diagonal
    net.run(0.5, 1e-3)
    np.testing.assert_allclose(np.angle(np.exp(1j * (net.theta - 2.0 * omega))), 0.0, atol=1e-9)


def test_run_takes_the_fewest_steps_of_at_most_dt():
    def euler():
        return OscillatorNetwork([3.0, 5.0], 2.0, [[0.0, 1.0], [-1.0, 0.0]], method="euler", theta0=[0.0, 2.0])
    once, stepped = euler(), euler()
    once.run(0.01, 0.01)            # one step, not two halves (euler's two halves land elsewhere)
    stepped.step(0.01)
    np.testing.assert_array_equal(once.theta, stepped.theta)
    short = euler()
    short.run(0.004, 0.01)          # shorter than dt: one step of the whole duration
    stepped = euler()
    stepped.step(0.004)
    np.testing.assert_array_equal(short.theta, stepped.theta)
    uneven, stepped = euler(), euler()
    uneven.run(0.0035, 0.001)       # 3.5 steps' worth: four steps of 0.875 ms, none longer than dt
    for _ in range(4):
        stepped.step(0.0035 / 4)
    np.testing.assert_allclose(uneven.theta, stepped.theta, rtol=0, atol=1e-15)


def test_a_bad_dt_names_the_limit_only_when_there_is_one():
    from cpg_core.network import check_dt
    assert check_dt(0.01, maximum=0.01) == 0.01
    with pytest.raises(CpgConfigError, match=r"dt = 0\.5.*seconds > 0 and <= 0\.1"):
        check_dt(0.5, maximum=0.1)
    with pytest.raises(CpgConfigError, match=r"dt = -1.*seconds > 0\b") as info:
        check_dt(-1.0)
    assert "<=" not in str(info.value)


def _paper_net(method="rk4"):
    return OscillatorNetwork(np.linspace(8.0, 11.0, 4), 4.0, GAITS["walk"].phase_offsets, amplitude=2.0,
                             theta0=np.linspace(0.0, 2.0, 4), r0=1.5, method=method)


def _paper_pair():
    return _paper_net(), _paper_net()


@pytest.mark.parametrize("change", [
    lambda net: net.set_omega(12.0),
    lambda net: net.set_omega_unchecked(np.full(4, 12.0)),
    lambda net: net.set_amplitude(1.0),
    lambda net: net.set_mu(3.0),
    lambda net: net.set_damping(2.0),
    lambda net: net.set_coupling(coupling=1.0 * np.ones((4, 4))),
    lambda net: net.set_phase_offsets_unchecked(GAITS["trot"].phase_offsets),
    lambda net: net.set_state(theta=np.zeros(4)),
    lambda net: net.hold([True, False, False, False]),
    lambda net: (net.y.__setitem__((1, 0, 2), 0.5), net.invalidate()),   # the state written directly
], ids=["omega", "omega_unchecked", "amplitude", "mu", "damping", "coupling", "offsets", "state", "hold",
        "invalidate"])
def test_every_change_drops_the_cached_first_stage(change):
    """state_derivative caches f(y) as the next step's first stage; a step after any change must not use it."""
    cached, fresh = _paper_pair()
    cached.state_derivative()
    for net in (cached, fresh):
        change(net)
        net.step(0.01)
    np.testing.assert_array_equal(cached.y, fresh.y)


def test_zero_is_an_allowed_amplitude_and_damping_and_words_are_refused():
    net = OscillatorNetwork([10.0, 10.0], 1.0, np.zeros((2, 2)), amplitude=0.0, damping=0.0)   # the edges
    assert np.all(net.amplitude == 0.0) and np.all(net.damping == 0.0)
    with pytest.raises(CpgConfigError, match=r"omega.*'fast'.*a finite number or a sequence of 2"):
        net.set_omega("fast")
    with pytest.raises(CpgConfigError, match=r"damping.*every value >= 0"):
        net.set_damping(-0.1)
    with pytest.raises(CpgConfigError, match=r"amplitude R.*every value >= 0"):
        net.set_amplitude(-0.1)


def test_the_first_stage_is_computed_when_nothing_is_cached():
    net, _ = _paper_pair()
    k1 = net.state_derivative().copy()            # nothing cached yet: f(y) itself
    np.testing.assert_array_equal(k1[:, 0], np.stack(net.derivatives()))
    assert np.any(k1 != 0.0)


def test_held_says_which_oscillators_are_held_and_a_bad_mask_is_refused():
    net, _ = _paper_pair()
    assert not net.held.any()
    net.hold([False, True, False, True])
    assert net.held.tolist() == [False, True, False, True]
    for bad in ([True] * 3, [True] * 5, [[True]] * 4):
        with pytest.raises(CpgConfigError, match=r"hold mask.*a boolean sequence of length 4"):
            net.hold(bad)


def test_the_state_views_and_the_defaults():
    net = OscillatorNetwork([1.0, 2.0, 3.0], 0.5, 0.0, rdot0=[0.1, 0.2, 0.3])   # the size from omega alone
    assert net.n == 3 and np.all(net.amplitude == 1.0) and np.all(net.r == 1.0)   # R = 1, r starts at R
    assert np.all(net.damping == 1.5) and np.all(net.mu == 1.0)                    # the paper's damping
    np.testing.assert_array_equal(net.coupling, 0.5 * (1.0 - np.eye(3)))          # a scalar: no self-coupling
    np.testing.assert_array_equal(net.rdot, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(net.theta, [0.0, 0.0, 0.0])
    net.set_state(theta=[0.0, math.pi / 2, 3 * math.pi / 2], r=[2.0, 2.0, 2.0])
    np.testing.assert_allclose(net.output(), [2.0, 4.0, 0.0], atol=1e-12)        # eq. (3): r (1 + sin theta)


def test_wrong_shapes_and_batch_sizes_are_refused():
    net = OscillatorNetwork(np.full(4, 10.0), 1.0, np.zeros((4, 4)))
    for bad in (np.ones(5), np.ones((4, 1))):
        with pytest.raises(CpgConfigError, match=r"(?s)omega.*a scalar or a sequence of length 4"):
            net.set_omega(bad)
    with pytest.raises(CpgConfigError, match=r"theta.*shape \(4,\)"):
        net.set_state(theta=[0.0, 1.0, 2.0])
    assert OscillatorNetwork(np.full(4, 10.0), 1.0, np.zeros((4, 4)), batch=1).theta.shape == (1, 4)
    with pytest.raises(CpgConfigError, match=r"batch"):
        OscillatorNetwork(np.full(4, 10.0), 1.0, np.zeros((4, 4)), batch=0)
    with pytest.raises(CpgConfigError, match=r"number of oscillators"):
        OscillatorNetwork(0.0, 0.0, 0.0, n=0)
    for bad in ("strong", object(), [[1.0, 2.0], [3.0]]):   # not numbers; ragged rows
        with pytest.raises(CpgConfigError, match=r"coupling lambda.*a finite 4 x 4 matrix"):
            net.set_coupling(coupling=bad)


def test_a_new_method_starts_from_a_fresh_first_stage():
    switched, _ = _paper_pair()
    switched.state_derivative()
    switched.set_method("euler")
    switched.step(0.01)
    euler = _paper_net("euler")
    euler.step(0.01)
    np.testing.assert_array_equal(switched.y, euler.y)
