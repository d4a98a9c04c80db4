"""Smoke test of the LocomotionController contract (the facade cpg_ros and sim_bridge use)."""
import math

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController


def test_controller_contract_smoke():
    ctrl = LocomotionController()
    assert len(ctrl.joint_names) == 12 and ctrl.gait == "walk" and ctrl.frequency_hz == 2.0
    assert set(ctrl.gait_names) == {"walk", "trot", "pace", "bound"}
    t = ctrl.step(0.005)
    assert t.positions.shape == (12,) and t.velocities.shape == (12,) and isinstance(t.clamped, int)
    assert np.all(np.isfinite(t.positions)) and np.all(np.isfinite(t.velocities))
    ctrl.set_gait("trot")
    assert ctrl.transition_in_progress
    for _ in range(400):
        ctrl.step(0.005)
    assert not ctrl.transition_in_progress
    st = ctrl.state()
    assert st.phases.shape == (12,) and np.all((st.phases >= 0) & (st.phases < 2 * math.pi))
    assert st.gait == "trot" and len(st.oscillator_names) == 12
    with pytest.raises(CpgConfigError, match="gallop"):
        ctrl.set_gait("gallop")
    with pytest.raises(CpgConfigError, match="frequency_hz"):
        ctrl.set_frequency(float("nan"))
    assert ctrl.gait == "trot" and ctrl.frequency_hz == 2.0
