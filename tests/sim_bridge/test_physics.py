"""The simulated ERS-7 (real PyBullet, DIRECT): URDF against the profile, standing, servo limits, target clamping."""
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from cpg_core.errors import CpgConfigError
from cpg_core.profile import load_robot_profile
from sim_bridge.physics import AiboSim, find_urdf
from sim_bridge.urdf_gen import generate_urdf

PROFILE = load_robot_profile("aibo_ers7")


@pytest.fixture(scope="module")
def sim():
    s = AiboSim(profile="aibo_ers7", config="sim_physics.yaml", gui=False)
    yield s
    s.close()


def test_urdf_joints_match_the_profile_names_order_limits_and_speeds():
    root = ET.parse(find_urdf("aibo_ers7.urdf")).getroot()
    revolute = [j for j in root.findall("joint") if j.get("type") == "revolute"]
    assert tuple(j.get("name") for j in revolute) == PROFILE.joint_names
    for j, pj in zip(revolute, PROFILE.joints):
        limit = j.find("limit")
        assert float(limit.get("lower")) == pytest.approx(pj.lower, abs=1e-5)
        assert float(limit.get("upper")) == pytest.approx(pj.upper, abs=1e-5)
        assert float(limit.get("velocity")) == pytest.approx(pj.max_velocity)


def test_committed_urdf_is_the_generators_output():
    """Editing the profile or the geometry YAML without regenerating the URDF fails here."""
    assert find_urdf("aibo_ers7.urdf").read_text(encoding="utf-8") == generate_urdf()


def _suspend(sim):
    """Hold the trunk fixed 0.4 m above the floor (a test stand), legs free."""
    import pybullet as pb
    sim.reset()
    sim.set_base_pose([0, 0, 0.4])
    pos, orn = pb.getBasePositionAndOrientation(sim.robot, physicsClientId=sim.client_id)  # trunk level
    return pb.createConstraint(sim.robot, -1, -1, -1, pb.JOINT_FIXED, [0, 0, 0], [0, 0, 0], pos,
                               childFrameOrientation=orn, physicsClientId=sim.client_id)


def _release(sim, constraint):
    import pybullet as pb
    pb.removeConstraint(constraint, physicsClientId=sim.client_id)


def _feet_in_trunk(sim, q):
    import pybullet as pb
    for j, v in zip(sim._jidx, q):
        pb.resetJointState(sim.robot, j, float(v), 0.0, physicsClientId=sim.client_id)
    return sim.foot_positions() - sim.base_pose()[0]


def test_model_mass_and_sign_conventions(sim):
    """Profile convention: +J1 swings a front foot forward and a hind foot backward, +J2 moves a foot outward,
    +knee moves a front foot forward (elbow points back) and a hind foot backward (knee points forward)."""
    assert 1.5 < sim.total_mass < 1.7
    hold = _suspend(sim)
    try:
        q0 = np.zeros(12)
        base = _feet_in_trunk(sim, q0)
        fore = np.array([1, 1, -1, -1])
        side = np.array([1, -1, -1, 1])
        for role in ("j1", "j3"):
            q = q0.copy()
            for leg in ("LF", "RF", "RH", "LH"):
                q[PROFILE.index(PROFILE.joint(leg, role).name)] = 0.3
            dx = (_feet_in_trunk(sim, q) - base)[:, 0]
            assert np.all(dx * fore > 0.01), (role, dx)
        q = q0.copy()
        for leg in ("LF", "RF", "RH", "LH"):
            q[PROFILE.index(PROFILE.joint(leg, "j2").name)] = 0.3
        dy = (_feet_in_trunk(sim, q) - base)[:, 1]
        assert np.all(dy * side > 0.01), dy
        # Straight legs: J1 axis to ball centre 134.7 mm (front), 135.8 mm (hind); feet below the hips.
        assert np.allclose(-base[:, 2], [0.1347, 0.1347, 0.1358, 0.1358], atol=0.001)
    finally:
        _release(sim, hold)


def test_standing_still_is_stable_at_the_nominal_height(sim):
    sim.reset()
    assert 0.13 < sim.nominal_height < 0.15
    p0, _ = sim.base_pose()
    sim.step(3000)
    p, q = sim.base_pose()
    contacts, forces = sim.foot_contacts()
    assert abs(p[2] - 0.14) < 0.01 and np.linalg.norm(p[:2] - p0[:2]) < 0.005
    assert np.all(np.abs(sim.roll_pitch_yaw()[:2]) < 0.05) and not sim.fallen()
    assert contacts.all() and forces.sum() == pytest.approx(sim.total_mass * 9.81, rel=0.05)
    assert sim.sim_time == pytest.approx(3.0)


def test_servo_speed_limit_is_respected(sim):
    """On a test stand (no impacts), a large step of every target runs each joint at its speed limit, not above."""
    hold = _suspend(sim)
    try:
        q = sim.stand_pose()
        sim.set_targets(q)
        sim.step(200)
        step = np.where([j.role == "j1" for j in PROFILE.joints], 0.5, 0.6)
        sim.set_targets(q + step)
        peak = np.zeros(12)
        for _ in range(300):
            sim.step()
            peak = np.maximum(peak, np.abs(sim.joint_states()[1]))
        assert np.all(peak <= PROFILE.max_velocity * 1.01), peak
        assert np.all(peak >= PROFILE.max_velocity * 0.98), peak  # it did run into the limit
        assert np.allclose(sim.joint_states()[0], sim.targets, atol=0.01)
    finally:
        _release(sim, hold)


def test_set_targets_clamps_to_the_limits_and_reports_the_count(sim):
    sim.reset()
    q = sim.stand_pose()
    q[0], q[4], q[11] = 10.0, -10.0, 3.0
    assert sim.set_targets(q) == 3
    t = sim.targets
    assert t[0] == pytest.approx(PROFILE.upper[0]) and t[4] == pytest.approx(PROFILE.lower[4])
    assert t[11] == pytest.approx(PROFILE.upper[11])
    assert sim.set_targets(sim.stand_pose()) == 0


@pytest.mark.parametrize("bad", [np.zeros(11), np.full(12, np.nan), [[0.0] * 12]])
def test_set_targets_rejects_bad_input_and_keeps_the_old_targets(sim, bad):
    sim.reset()
    before = sim.targets
    with pytest.raises(CpgConfigError, match="joint targets"):
        sim.set_targets(bad)
    assert np.array_equal(sim.targets, before)


def test_friction_override_is_validated():
    with pytest.raises(CpgConfigError, match="friction"):
        AiboSim(friction=-1.0)


def _physics_config(tmp_path, **physics):
    import yaml
    from cpg_core.config import load_yaml
    cfg = load_yaml("sim_physics.yaml")
    cfg["physics"].update(physics)
    path = tmp_path / "sim_physics_test.yaml"
    path.write_text(yaml.safe_dump(cfg), encoding="utf-8")
    return str(path)


def test_constraint_solver_is_validated_and_dantzig_is_selectable(tmp_path, capfd):
    with pytest.raises(CpgConfigError, match="constraint_solver.*dantzig.*sequential_impulse"):
        AiboSim(config=_physics_config(tmp_path, constraint_solver="gauss"))
    with AiboSim(config=_physics_config(tmp_path, constraint_solver="dantzig")) as s:
        s.reset()
        s.step(500)
        assert s.foot_contacts()[0].all() and not s.fallen()
    assert "Dantzig" not in capfd.readouterr().out  # PyBullet's solver announcement kept off stdout


def test_generated_model_has_only_the_actuated_joints_and_foot_balls_collide(sim):
    """Fixed parts are merged into their links (a faster step): 12 joints; the feet are the shanks' only shapes."""
    import pybullet as pb
    c = sim.client_id
    assert pb.getNumJoints(sim.robot, physicsClientId=c) == 12
    shapes = {j: [s[2] for s in pb.getCollisionShapeData(sim.robot, j, physicsClientId=c)] for j in range(-1, 12)}
    assert shapes[-1] == [pb.GEOM_BOX]
    feet = {sim._jidx[PROFILE.index(PROFILE.joint(leg, "j3").name)] for leg in PROFILE.legs}
    assert all(shapes[j] == ([pb.GEOM_SPHERE] if j in feet else []) for j in range(12)), shapes
