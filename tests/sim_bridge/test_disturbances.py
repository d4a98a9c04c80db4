"""The simulator's test conditions (sim_bridge.disturbances): rough and sloped ground where `height_at` says,
reproducible from a seed, and a push on the trunk that moves it as its impulse says."""
import math

import numpy as np
import pybullet as pb
import pytest

from cpg_core.errors import CpgConfigError
from sim_bridge.disturbances import terrain_from_dict
from sim_bridge.feedback_loop import Push
from sim_bridge.physics import AiboSim
from sim_bridge.runner import run_gait


def ground_z(sim: AiboSim, x: float, y: float) -> float:
    hit = pb.rayTest([x, y, 1.0], [x, y, -1.0], physicsClientId=sim.client_id)[0]
    assert hit[0] == sim.plane
    return hit[3][2]


def test_rough_ground_is_the_seeded_heightfield_and_the_robot_stands_on_it():
    terrain = terrain_from_dict({"kind": "rough", "height_m": 0.02, "seed": 3})
    with AiboSim(terrain=terrain) as sim:
        sim.reset()
        # grid vertices: the surface passes exactly through each cell's height
        vertices = [(37, 101), (63, 175), (400, 250)]   # (column along x, row along y), away from the robot
        for x, y in [(-2.0 + j * 0.04, -7.0 + i * 0.04) for j, i in vertices]:
            assert ground_z(sim, x, y) == pytest.approx(terrain.height_at(x, y), abs=1e-4)
        heights = [terrain.height_at(x, 0.3) for x in np.linspace(0, 5, 50)]
        assert 0.015 < max(heights) <= 0.02 and -0.02 <= min(heights) < -0.015
        assert np.any(sim.foot_contacts()[0]) and not sim.fallen()
    same = terrain_from_dict({"kind": "rough", "height_m": 0.02, "seed": 3})
    other = terrain_from_dict({"kind": "rough", "height_m": 0.02, "seed": 4})
    assert same.height_at(1.0, 0.5) == terrain.height_at(1.0, 0.5) != other.height_at(1.0, 0.5)


def test_a_slope_rises_along_x_and_heights_are_measured_above_it():
    terrain = terrain_from_dict({"kind": "slope", "slope_deg": 10.0})
    with AiboSim(terrain=terrain) as sim:
        sim.reset()
        assert ground_z(sim, 1.0, 0.0) == pytest.approx(math.tan(math.radians(10.0)), abs=1e-6)
        assert not sim.fallen() and np.any(sim.foot_contacts()[0])
    m = run_gait("trot", 2.0, terrain=terrain, warmup_s=0.5)
    assert not m.fell


def test_a_push_moves_the_trunk_by_its_impulse_and_bad_pushes_are_rejected():
    with AiboSim() as sim:
        sim.reset()
        sim.push([0.0, 20.0, 0.0], duration_s=0.05)   # 1 N s to the left
        sim.step(50)
        vy = sim.base_velocity()[0][1]
        assert 0.3 < vy * sim.total_mass < 1.0       # most of the 1 N s, less what the feet's friction took
        with pytest.raises(CpgConfigError, match=r"push force = \[nan, 0.0, 0.0\] is not allowed: expected 3 finite"):
            sim.push([float("nan"), 0.0, 0.0], 0.1)
        with pytest.raises(CpgConfigError, match=r"push duration_s = 0.0 is not allowed"):
            sim.push([1.0, 0.0, 0.0], 0.0)
    with pytest.raises(CpgConfigError, match=r"terrain.kind = 'lava' is not allowed: expected one of"):
        terrain_from_dict({"kind": "lava"})


def test_the_runner_pushes_and_the_feedback_reflex_answers_a_roll():
    push = [Push(1.0, (0.0, 8.0, 0.0), 0.1)]
    runs = {fb: run_gait("trot", 1.6, feedback=fb, pushes=push, warmup_s=0.5, record_series=True)
            for fb in (None, "feedback.yaml")}
    t = runs[None].series["t"]
    after = (t > 1.0) & (t < 1.6)
    rolls = {fb: np.asarray(m.series["roll"])[after] for fb, m in runs.items()}
    assert np.max(np.abs(rolls[None])) > 0.1                       # the push rolled the open-loop robot
    assert not np.array_equal(rolls[None], rolls["feedback.yaml"])  # and the closed loop answered differently
