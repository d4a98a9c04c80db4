"""The 12-oscillator AIBO network (paper Fig. 9): structure, start on the locked pattern, leg coupling options."""
import dataclasses
import math

import numpy as np
import pytest

from cpg_core import (AiboTopology, CpgConfigError, LocomotionController, load_gait_table, load_network_config,
                      load_robot_profile, network_config_from_dict, load_yaml)

PROFILE = load_robot_profile()
GAITS = load_gait_table()
CONFIG = load_network_config()


def _idx(leg, role):
    return PROFILE.index(PROFILE.joint(leg, role).name)


@pytest.mark.parametrize("direction", ["two_way", "one_way"])
def test_coupling_structure(direction):
    topo = AiboTopology(PROFILE, GAITS.legs)
    spec = dataclasses.replace(CONFIG.aibo, leg_coupling_direction=direction, leg_coupling=6.0)
    lam = topo.coupling(spec)
    j1 = [_idx(leg, "j1") for leg in PROFILE.legs]
    for i in j1:
        for j in j1:
            assert lam[i, j] == (0.0 if i == j else spec.body_coupling)
    for leg in PROFILE.legs:
        a, b, c = (_idx(leg, r) for r in ("j1", "j2", "j3"))
        assert lam[b, a] == 6.0 and lam[c, b] == 6.0          # J1 drives J2 drives J3
        assert lam[a, b] == lam[b, c] == (6.0 if direction == "two_way" else 0.0)
        assert lam[c, a] == lam[a, c] == 0.0                  # a chain, not a triangle
    # nothing couples a leg oscillator to another leg's J2/J3
    assert np.count_nonzero(lam) == 12 + 4 * (4 if direction == "two_way" else 2)


@pytest.mark.parametrize("direction", ["two_way", "one_way"])
def test_linearisation_of_the_aibo_network_is_stable(direction):
    topo = AiboTopology(PROFILE, GAITS.legs)
    spec = dataclasses.replace(CONFIG.aibo, leg_coupling_direction=direction)
    lam = topo.coupling(spec)
    jac = lam - np.diag(lam.sum(axis=1))                      # -L at any consistent pattern
    eig = np.sort(np.linalg.eigvals(jac).real)
    assert abs(eig[-1]) < 1e-9 and eig[-2] < -0.5             # one neutral mode (global phase), rest decays


@pytest.mark.parametrize("direction", ["two_way", "one_way"])
def test_controller_starts_locked_and_switches_with_either_leg_coupling(direction):
    data = load_yaml("cpg_network.yaml")
    data["aibo_network"]["leg_coupling_direction"] = direction
    cfg = network_config_from_dict(data)
    ctrl = LocomotionController(network=cfg, gait="walk")
    assert ctrl.scheduler.error(np.arange(12)) < 1e-12
    th = ctrl.state().phases
    # intra-leg leads from the mapping: J2 and J3 lead J1 by a quarter cycle
    for leg in PROFILE.legs:
        for role in ("j2", "j3"):
            lead = (th[_idx(leg, role)] - th[_idx(leg, "j1")]) % (2 * math.pi)
            assert lead == pytest.approx(math.pi / 2, abs=1e-9)
    ctrl.set_gait("pace")
    t = 0.0
    while ctrl.transition_in_progress and t < 2.0:
        ctrl.step(0.005)
        t += 0.005
    assert t < 0.5 and ctrl.scheduler.error(np.arange(12)) < 0.05


def test_bad_network_config_values_raise():
    data = load_yaml("cpg_network.yaml")
    for section, key, value in [("aibo_network", "leg_coupling_direction", "sideways"),
                                ("aibo_network", "mu", -1.0), ("body_network", "amplitude", float("nan")),
                                ("integration", "method", "rk45"), ("transition", "profile", "cubic"),
                                ("integration", "max_step_s", 0.0)]:
        bad = {k: dict(v) for k, v in data.items()}
        bad[section][key] = value
        with pytest.raises(CpgConfigError) as exc:
            network_config_from_dict(bad)
        assert key in exc.value.parameter or section in exc.value.parameter


@pytest.mark.parametrize("method", ["euler", "midpoint"])
def test_integration_method_is_configurable(method):
    data = load_yaml("cpg_network.yaml")
    data["integration"]["method"] = method
    data["integration"]["max_step_s"] = 0.002
    ctrl = LocomotionController(network=network_config_from_dict(data))
    assert ctrl.network.method.name == method
    ref = LocomotionController()
    for _ in range(100):
        a, b = ctrl.step(0.01), ref.step(0.01)
    # a locked network at constant w is integrated exactly by any method; the outputs agree
    np.testing.assert_allclose(a.positions, b.positions, atol=1e-6)
