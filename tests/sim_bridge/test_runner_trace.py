"""The runner replaying a controller trace is the same run; mass_scale scales the robot; bad options are refused."""
import pytest

from cpg_core import CpgConfigError, load_mapping
from sim_bridge.physics import AiboSim
from sim_bridge.runner import controller_trace, physics_steps_per_tick, run_gait

pytestmark = pytest.mark.sim


def test_replaying_the_controller_trace_reproduces_the_run_exactly():
    with AiboSim(friction=0.6) as sim:
        mapping = load_mapping("sim_tuned", sim.profile)
        live = run_gait("trot", 2.0, mapping=mapping, sim=sim, seed=3, frequency_hz=2.2, amplitude=0.9)
        dt = physics_steps_per_tick(200.0, sim.dt) * sim.dt
        trace = controller_trace("trot", 500, dt, mapping, sim.profile, frequency_hz=2.2, amplitude=0.9)
        replay = run_gait("trot", 2.0, sim=sim, seed=3, trace=trace)     # a longer trace: its prefix is used
        assert replay.to_dict() == {**live.to_dict(), "wall_time_s": replay.wall_time_s}
        assert replay.frequency_hz == pytest.approx(2.2)
        with pytest.raises(CpgConfigError, match="trace"):
            run_gait("trot", 3.0, sim=sim, trace=trace)                  # 2.5 s of targets for a 3 s run


def test_mass_scale_scales_every_link_and_is_validated():
    with AiboSim() as nominal, AiboSim(mass_scale=1.1) as heavy:
        assert heavy.total_mass == pytest.approx(1.1 * nominal.total_mass)
    for bad in (0.0, float("nan"), "1.1"):
        with pytest.raises(CpgConfigError, match="mass_scale"):
            AiboSim(mass_scale=bad)
