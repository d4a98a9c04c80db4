"""Acceptance (issue 2, item 4): an online amplitude command follows paper eq. (2) in the running 12-oscillator
controller: every oscillator's radius moves exactly like a lone eq. (2) oscillator stepped to the new R
(second order, the configured damping: a 2.8 % overshoot at the paper's 3/2), outputs continuous."""
import numpy as np
import pytest

from cpg_core import LocomotionController, OscillatorNetwork

DT = 0.002


def test_amplitude_command_follows_eq2_in_the_controller():
    ctrl = LocomotionController(gait="trot")
    for _ in range(500):
        ctrl.step(DT)
    spec = ctrl.config.aibo
    r_ref = spec.amplitude_ref
    assert np.allclose(ctrl.state().amplitudes, r_ref, atol=1e-9)
    lone = OscillatorNetwork([10.0], 0.0, [[0.0]], amplitude=0.5 * r_ref, mu=spec.mu, damping=spec.damping,
                             r0=r_ref, method=ctrl.config.method)
    substeps = max(1, int(np.ceil(DT / ctrl.config.max_step_s - 1e-9)))   # the controller's sub-stepping
    ctrl.set_amplitude(0.5)
    prev = ctrl.targets.positions
    radii, expected, max_jump = [], [], 0.0
    for _ in range(1000):
        cur = ctrl.step(DT)
        for _ in range(substeps):
            lone.step(DT / substeps)
        radii.append(ctrl.state().amplitudes.copy())
        expected.append(float(lone.r[0]))
        max_jump = max(max_jump, float(np.max(np.abs(cur.positions - prev))))
        prev = cur.positions
    radii, expected = np.array(radii), np.array(expected)
    np.testing.assert_allclose(radii, np.repeat(expected[:, None], radii.shape[1], axis=1), atol=1e-9)
    step = 0.5 * r_ref
    undershoot = (0.5 * r_ref - radii.min()) / step * 100          # overshoot below the new, lower level
    if spec.damping == pytest.approx(1.5):
        assert undershoot == pytest.approx(2.8, abs=0.3)
    assert radii[-1] == pytest.approx(np.full(12, 0.5 * r_ref), abs=1e-4)
    assert max_jump < 0.04                                          # rad per 2 ms tick: no jump
