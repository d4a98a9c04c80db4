"""LocomotionController commands: set_gait / set_frequency / set_amplitude / stop / start / perturb, bad inputs."""
import math

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController


def _run(ctrl, seconds, dt=0.005):
    out = None
    for _ in range(int(round(seconds / dt))):
        out = ctrl.step(dt)
    return out


def _phase_rate(ctrl, seconds=1.0, dt=0.002):
    """Mean phase velocity of LF J1 (rad/s) over ``seconds``."""
    th = [ctrl.state().phases[0]]
    for _ in range(int(round(seconds / dt))):
        ctrl.step(dt)
        th.append(ctrl.state().phases[0])
    return (np.unwrap(th)[-1] - th[0]) / seconds


def test_defaults_from_the_mapping_and_config():
    ctrl = LocomotionController()
    assert ctrl.gait == "walk" and ctrl.frequency_hz == 2.0 and ctrl.amplitude == 1.0 and ctrl.running
    assert ctrl.joint_names == ctrl.profile.joint_names and ctrl.time == 0.0
    assert not ctrl.transition_in_progress
    assert ctrl.scheduler.error(np.arange(12)) < 1e-12   # starts on its locked pattern
    assert _phase_rate(ctrl) == pytest.approx(2 * math.pi * 2.0, rel=1e-6)


def test_set_frequency_slews_smoothly_to_the_new_rate():
    ctrl = LocomotionController()
    rate_hz_per_s = ctrl.config.frequency_rate_hz_per_s      # config/cpg_network.yaml
    prev = ctrl.step(0.002)
    ctrl.set_frequency(3.0)
    assert ctrl.frequency_hz == 3.0
    max_jump, dt = 0.0, 0.002
    oscillator_hz = [ctrl._omega / (2 * math.pi)]
    for _ in range(200):
        cur = ctrl.step(dt)
        oscillator_hz.append(ctrl._omega / (2 * math.pi))
        max_jump = max(max_jump, float(np.max(np.abs(cur.positions - prev.positions))))
        prev = cur
    assert max_jump < 0.04
    # The oscillator frequency ramps at the configured rate (1 Hz at 4 Hz/s: 0.25 s), never jumps
    steps = np.diff(oscillator_hz)
    assert steps.max() <= rate_hz_per_s * dt * (1 + 1e-9) and steps.min() >= 0.0
    ramp_s = 1.0 / rate_hz_per_s
    assert oscillator_hz[int(0.5 * ramp_s / dt)] == pytest.approx(2.0 + 0.5, abs=0.02)   # half-way at half time
    assert oscillator_hz[int(1.2 * ramp_s / dt)] == pytest.approx(3.0)
    assert _phase_rate(ctrl) == pytest.approx(2 * math.pi * 3.0, rel=1e-6)


def test_set_amplitude_stop_and_start():
    ctrl = LocomotionController()
    m = ctrl.mapping.for_gait("walk")
    ctrl.set_amplitude(0.5)
    _run(ctrl, 2.0)
    assert np.allclose(ctrl.state().amplitudes, 0.5 * ctrl.config.aibo.amplitude_ref, atol=1e-4)
    ctrl.stop()
    assert not ctrl.running and ctrl.amplitude == 0.5
    prev = ctrl.step(0.005)
    max_jump = 0.0
    for _ in range(400):
        cur = ctrl.step(0.005)
        max_jump = max(max_jump, float(np.max(np.abs(cur.positions - prev.positions))))
        prev = cur
    np.testing.assert_allclose(prev.positions, np.clip(m.centre, ctrl.profile.lower, ctrl.profile.upper),
                               atol=1e-3)                    # stance pose = the mapping centres
    assert np.max(np.abs(prev.velocities)) < 0.05
    assert max_jump < 0.03                                   # ramped, not cut
    ctrl.start()
    _run(ctrl, 2.0)
    assert ctrl.running
    assert np.allclose(ctrl.state().amplitudes, 0.5 * ctrl.config.aibo.amplitude_ref, atol=1e-4)


def test_set_gait_same_gait_is_a_no_op_and_state_reports_the_gait():
    ctrl = LocomotionController(gait="trot")
    ctrl.set_gait("trot")
    assert not ctrl.transition_in_progress
    ctrl.set_gait("bound")
    assert ctrl.transition_in_progress and ctrl.state().gait == "bound" and ctrl.gait == "bound"
    _run(ctrl, 0.5)
    assert not ctrl.state().transition_in_progress


def test_large_dt_is_sub_stepped():
    a, b = LocomotionController(), LocomotionController()
    ta = a.step(0.05)
    for _ in range(5):
        tb = b.step(0.01)
    assert a.time == pytest.approx(b.time)
    np.testing.assert_allclose(ta.positions, tb.positions, atol=1e-12)


BAD_COMMANDS = [
    ("set_gait", ("gallop",), "gait"),
    ("set_gait", (None,), "gait"),
    ("set_gait", (3,), "gait"),
    ("set_frequency", (float("nan"),), "frequency_hz"),
    ("set_frequency", (float("inf"),), "frequency_hz"),
    ("set_frequency", (0.0,), "frequency_hz"),
    ("set_frequency", (9.0,), "frequency_hz"),
    ("set_frequency", ("2",), "frequency_hz"),
    ("set_amplitude", (-0.1,), "amplitude"),
    ("set_amplitude", (float("nan"),), "amplitude"),
    ("set_amplitude", (2.0,), "amplitude"),
    ("set_amplitude", (True,), "amplitude"),
    ("perturb", (12, 0.1), "oscillator_index"),
    ("perturb", (-1, 0.1), "oscillator_index"),
    ("perturb", (0, float("nan")), "duration_s"),
    ("perturb", (0, -1.0), "duration_s"),
    ("step", (0.0,), "dt"),
    ("step", (-0.01,), "dt"),
    ("step", (float("nan"),), "dt"),
    ("step", (5.0,), "dt"),
    ("step", ("0.01",), "dt"),
]


@pytest.mark.parametrize("method,args,parameter", BAD_COMMANDS)
def test_bad_inputs_raise_and_leave_the_motion_unchanged(method, args, parameter):
    ctrl, twin = LocomotionController(), LocomotionController()
    _run(ctrl, 0.1)
    _run(twin, 0.1)
    with pytest.raises(CpgConfigError) as exc:
        getattr(ctrl, method)(*args)
    assert exc.value.parameter == parameter and "expected" in str(exc.value)
    assert (ctrl.gait, ctrl.frequency_hz, ctrl.amplitude, ctrl.time) == \
        (twin.gait, twin.frequency_hz, twin.amplitude, twin.time)
    a, b = _run(ctrl, 0.5), _run(twin, 0.5)
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.velocities, b.velocities)


@pytest.mark.parametrize("kwargs,parameter", [
    (dict(gait="gallop"), "gait"),
    (dict(frequency_hz=-1.0), "frequency_hz"),
    (dict(frequency_hz=7.0), "frequency_hz"),
    (dict(amplitude=float("nan")), "amplitude"),
    (dict(frequency_range_hz=(0.0, 5.0)), "frequency_range_hz"),
    (dict(frequency_range_hz=(3.0, 1.0)), "frequency_range_hz"),
    (dict(amplitude_range=(-1.0, 1.0)), "amplitude_range"),
    (dict(mapping="nonexistent"), "config file"),
    (dict(frequency_range_hz=(0.1, 1.5)), "frequency_hz"),    # the mapping's 2 Hz default is outside
])
def test_bad_construction_raises(kwargs, parameter):
    with pytest.raises(CpgConfigError) as exc:
        LocomotionController(**kwargs)
    assert exc.value.parameter == parameter


def test_caller_ranges_are_enforced():
    ctrl = LocomotionController(frequency_range_hz=(1.0, 3.0), amplitude_range=(0.2, 1.0))
    ctrl.set_frequency(3.0)
    with pytest.raises(CpgConfigError, match=r"\[1.0, 3.0\]"):
        ctrl.set_frequency(3.5)
    with pytest.raises(CpgConfigError, match=r"\[0.2, 1.0\]"):
        ctrl.set_amplitude(1.2)


def test_state_snapshot():
    ctrl = LocomotionController()
    _run(ctrl, 0.37)
    st = ctrl.state()
    assert st.oscillator_names == ctrl.joint_names
    assert np.all((st.phases >= 0) & (st.phases < 2 * math.pi))
    np.testing.assert_allclose(st.outputs, st.amplitudes * np.sin(st.phases) / ctrl.config.aibo.amplitude_ref)
    st.phases[:] = 0.0                                      # a copy: the controller is unaffected
    assert ctrl.state().phases[3] != 0.0
