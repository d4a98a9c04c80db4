"""sim_touchdown_trim: the hind loci's touchdown phase moves against the hind footfalls' measured lag error, and
what it writes is a loadable foot-path mapping with the trim as a schedule over frequency x amplitude."""
import subprocess

import numpy as np
import pytest

from cpg_core.config import load_yaml
from cpg_core.mapping import mapping_from_dict
from cpg_core.profile import load_robot_profile
from sim_bridge.touchdown_trim import calibrate
from support.processes import executable_path, ros_env

pytestmark = pytest.mark.sim

PROFILE = load_robot_profile("aibo_ers7")


def test_the_trim_moves_against_the_measured_hind_error_and_keeps_the_best_iteration():
    data = load_yaml("mapping_sim_feet.yaml")
    data["gaits"]["trot"]["foot_path"]["hind"]["touchdown_phase_cycles"] = -0.05   # hind feet land late
    grid = {"frequencies_hz": [2.0], "amplitudes": [1.0], "frictions": [0.9], "duration_s": 5.0}
    best, history = calibrate(data, "trot", grid, iterations=2, gain=0.45, duration_s=5.0, log=lambda s: None)
    first, second = history
    assert first["trim"] == [[-0.05]]
    assert first["hind_error"][0][0] > 0.02            # late: positive error
    np.testing.assert_allclose(second["trim"], np.array(first["trim"]) + 0.45 * np.array(first["hind_error"]),
                               atol=1e-4)
    assert abs(second["hind_error"][0][0]) < abs(first["hind_error"][0][0])   # the trim took some of it out
    assert best is second["data"]
    trim = best["gaits"]["trot"]["foot_path"]["hind"]["touchdown_phase_cycles"]
    assert trim["frequency_hz"] == [2.0] and trim["amplitude"] == [1.0]
    assert mapping_from_dict(best, PROFILE).for_gait("trot").foot_path.scheduled


def test_a_joint_mapping_is_refused_with_exit_2(tmp_path):
    out = subprocess.run([str(executable_path("sim_bridge", "sim_touchdown_trim")), "--mapping", "sim_gaits",
                          "--gait", "trot", "--out", str(tmp_path / "m.yaml")],
                         capture_output=True, text=True, env=ros_env(), timeout=60)
    assert out.returncode == 2, out.stderr
    assert "a foot-path mapping" in out.stderr and not (tmp_path / "m.yaml").exists()
