"""More robots by profile: the Unitree A1 and the MIT Mini Cheetah from pybullet_data (real PyBullet, no ROS).

Profiles load and agree with their URDFs; the runner walks and trots each robot forward a little without falling
(short runs: the 30 s floors are README "More robots", measured with sim_gait_grid --profile).
"""
import dataclasses
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError
from cpg_core.kinematics import forward_kinematics, load_leg_geometries
from cpg_core.mapping import load_mapping
from cpg_core.profile import load_robot_profile
from sim_bridge.physics import AiboSim
from sim_bridge.robot_model import sim_model, with_overrides
from sim_bridge.runner import run_gait, runner_defaults

ROBOTS = ("a1", "mini_cheetah")
DURATION_S = 6.0


def urdf_joints(path: str) -> list[ET.Element]:
    return [j for j in ET.parse(path).getroot().iter("joint") if j.get("type") in ("revolute", "continuous")]


@pytest.mark.parametrize("robot", ROBOTS)
def test_profile_names_the_urdf_joints_in_its_order_and_its_limits(robot):
    profile = load_robot_profile(robot)
    model = sim_model(profile)
    joints = urdf_joints(model.urdf)
    assert [j.get("name") for j in joints] == list(profile.joint_names)
    for j, urdf in zip(profile.joints, joints):
        limit = urdf.find("limit")
        if urdf.get("type") == "revolute":    # the A1's: the profile keeps the URDF's range
            assert (j.lower, j.upper) == pytest.approx((float(limit.get("lower")), float(limit.get("upper"))),
                                                       abs=1e-5)
        assert j.max_effort is not None and j.max_effort > 0
    links = {link.get("name") for link in ET.parse(model.urdf).getroot().iter("link")}
    assert set(model.foot_links.values()) <= links
    assert {profile.leg_ends[leg] + "/" + profile.leg_sides[leg] for leg in profile.legs} == {
        "front/left", "front/right", "hind/left", "hind/right"}
    # Its default mapping in the runner (the A1's foot path, the Mini Cheetah's joint mapping) is written for it.
    default = runner_defaults(profile=robot)["mapping"]
    assert default in (robot, f"{robot}_feet") and load_mapping(default, profile).name == default


def test_a_mapping_for_another_robot_is_refused():
    with pytest.raises(CpgConfigError, match=r"mapping_a1.yaml.profile = 'a1'.*'mini_cheetah'"):
        load_mapping("a1", load_robot_profile("mini_cheetah"))


def test_bad_simulation_sections_are_refused_with_the_key():
    profile = load_robot_profile("a1")
    bad_feet = dataclasses.replace(profile, simulation=dict(profile.simulation, foot_links={"LF": "FL_toe"}))
    with pytest.raises(CpgConfigError, match="simulation.foot_links"):
        sim_model(bad_feet)
    wrong_link = dict(profile.simulation["foot_links"], LF="FL_nose")
    with pytest.raises(CpgConfigError, match="FL_nose"):
        AiboSim(dataclasses.replace(profile, simulation=dict(profile.simulation, foot_links=wrong_link)))
    with pytest.raises(CpgConfigError, match="pybullet_data"):
        missing = {"pybullet_data": "a1/none.urdf"}
        sim_model(dataclasses.replace(profile, simulation=dict(profile.simulation, urdf=missing)))
    physics = load_yaml("sim_physics.yaml")
    with pytest.raises(CpgConfigError, match="bandwith"):
        with_overrides(physics, {"servo": {"bandwith_per_s": 10.0}})
    assert with_overrides(physics, {"servo": {"bandwidth_per_s": 10.0}})["servo"]["bandwidth_per_s"] == 10.0
    assert physics["servo"]["bandwidth_per_s"] != 10.0    # a copy: the parsed config is unchanged


@pytest.mark.parametrize("robot", ROBOTS)
def test_sim_loads_the_urdf_with_the_profiles_feet_torques_and_stand_pose(robot):
    with AiboSim(robot) as sim:
        profile = sim.profile
        assert sim.joint_names == profile.joint_names
        by_name = {pb.getJointInfo(sim.robot, j, physicsClientId=sim.client_id)[1].decode(): j
                   for j in range(pb.getNumJoints(sim.robot, physicsClientId=sim.client_id))}
        for j, force in zip(profile.joints, sim._forces):
            assert force == j.max_effort
        sim.reset()
        contact, force = sim.foot_contacts()
        assert contact.all(), force          # standing on its four toes
        assert force.sum() == pytest.approx(sim.total_mass * 9.81, rel=0.05)
        q, _, _ = sim.joint_states()
        assert q == pytest.approx(sim.stand_pose(), abs=0.05)
        assert not sim.fallen()
        assert set(by_name) >= set(profile.joint_names)


@pytest.fixture(scope="module")
def runs():
    return {(robot, gait): run_gait(gait, DURATION_S, profile=robot, warmup_s=2.0)
            for robot in ROBOTS for gait in ("walk", "trot")}


@pytest.mark.parametrize("gait", ["walk", "trot"])
@pytest.mark.parametrize("robot", ROBOTS)
def test_runner_moves_each_robot_forward_without_falling(runs, robot, gait):
    m = runs[(robot, gait)]
    assert m.mapping == runner_defaults(profile=robot)["mapping"]
    assert not m.fell, m.fall_time_s
    assert m.forward_speed_mps > 0.1, m.forward_speed_mps
    assert all(0.05 < d < 0.95 for d in m.duty_factor.values()), m.duty_factor   # every toe steps
    assert m.max_lag_error <= 0.1, (m.footfall_lag, m.expected_lag)



@pytest.mark.parametrize("robot", ["a1", "mini_cheetah"])
def test_the_leg_geometry_matches_the_urdf_in_pybullet(robot):
    """forward_kinematics of the profile's geometry file puts each toe where PyBullet's URDF has it, for random
    joint angles (toe link frames read back in the trunk link's frame)."""
    prof = load_robot_profile(robot)
    geoms = load_leg_geometries(None, prof)
    with AiboSim(profile=robot) as sim:
        c, body = sim.client_id, sim.robot
        rng = np.random.default_rng(7)
        for _ in range(10):
            q = np.clip(rng.uniform(sim.lower, sim.upper), -1.5, 2.5)
            for j, v in zip(sim._jidx, q):
                pb.resetJointState(body, j, float(v), physicsClientId=c)
            base = pb.getBasePositionAndOrientation(body, physicsClientId=c)
            inertial = pb.getDynamicsInfo(body, -1, physicsClientId=c)[3:5]
            trunk = pb.multiplyTransforms(*base, *pb.invertTransform(*inertial))
            to_trunk = pb.invertTransform(*trunk)
            for leg, link in zip(prof.legs, sim._foot_links):
                toe = pb.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=c)[4]
                measured = np.array(pb.multiplyTransforms(*to_trunk, toe, [0, 0, 0, 1])[0])
                qi = [q[prof.index(prof.joint(leg, r).name)] for r in ("j1", "j2", "j3")]
                np.testing.assert_allclose(forward_kinematics(geoms[leg], qi), measured, atol=1e-6)


def test_the_metrics_report_of_another_robot_leaves_out_the_ers7s_paper_mapping(tmp_path):
    """sim_gait_metrics --profile a1 --mappings <its default>: the ERS-7 report's paper comparison is skipped, as
    mapping_paper.yaml is written for the ERS-7."""
    from sim_bridge.report import write_report
    default = runner_defaults(profile="a1")["mapping"]
    rows = write_report(tmp_path, gaits=["trot"], mappings=[default], duration_s=2.0, profile="a1")
    assert [m.mapping for m in rows] == [default]
    assert (tmp_path / f"gait_{default}_trot.png").exists()
