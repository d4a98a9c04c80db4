"""aibo_node's `imu` and `foot_contacts`: a real aibo_node process against the mock URBI server over loopback TCP,
read by a real DDS probe; and the same topics of sim_node side by side, to show the two bridges' layouts match."""
import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import Imu, JointState

from cpg_core.config import load_yaml
from cpg_core.controller import LocomotionController
from cpg_core.profile import load_robot_profile

from support.processes import NodeProcess

PROFILE = load_robot_profile("aibo_ers7")
NAMES = list(PROFILE.joint_names)
FEET = ["lf_foot", "rf_foot", "rh_foot", "lh_foot"]
CFG = load_yaml("mock_urbi_server.yaml")
G = CFG["body"]["gravity_mps2"]
NOISE = load_yaml("aibo_ers7.yaml")["sensors"]["accelerometer"]["noise_mps2"]

pytestmark = [pytest.mark.timeout(90), pytest.mark.realtime]


def stance_pose() -> list[float]:
    """The CPG's stance pose (mapping centres, where cpg/stop brings the legs), radians in profile order."""
    ctrl = LocomotionController(gait="walk")
    ctrl.stop()
    for _ in range(1000):
        targets = ctrl.step(0.005)
    return [float(p) for p in targets.positions]


STANCE = stance_pose()


class Sensors:
    """The probe's view of one bridge: every imu, foot_contacts and joint_states message; /diagnostics values."""

    def __init__(self, probe, ns: str = "") -> None:
        self.probe = probe
        self.imu: list = []
        self.contacts: list = []
        self.states: list = []
        self.diag: dict = {}
        node = probe.node
        node.create_subscription(Imu, f"{ns}/imu", self.imu.append, 50)
        node.create_subscription(JointState, f"{ns}/foot_contacts", self.contacts.append, 50)
        node.create_subscription(JointState, f"{ns}/joint_states", self.states.append, 50)
        node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, 10)
        self.targets = node.create_publisher(JointState, f"{ns}/joint_targets", 10)

    def _on_diag(self, msg) -> None:
        for st in msg.status:
            if st.name == "aibo_bridge: URBI link":
                self.diag = {kv.key: kv.value for kv in st.values}

    def publish(self, positions) -> None:
        msg = JointState()
        msg.name, msg.position = NAMES, [float(p) for p in positions]
        self.targets.publish(msg)

    def drive_until(self, positions, condition, timeout: float, what: str) -> None:
        """Publish targets every ~20 ms (like the CPG) until `condition`."""
        self.probe.publish_until(lambda: self.publish(positions), condition, timeout, what)


def accel(msg: Imu) -> tuple[float, float, float]:
    a = msg.linear_acceleration
    return a.x, a.y, a.z


def pressed(msg: JointState) -> list[float]:
    return list(msg.position)


def at_stance(srv) -> bool:
    degrees = srv.call(lambda s: [s.world.devices[j.urbi.device].position for j in PROFILE.joints])
    return all(abs(d - math.degrees(p)) < 0.01 for d, p in zip(degrees, STANCE))


@pytest.fixture
def node(server):
    """aibo_node connected to the mock; the test ends it (and checks how it ended)."""
    with NodeProcess("aibo_bridge", "aibo_node", ["--ros-args", "-p", f"port:={server.port}"]) as proc:
        proc.wait_for_line("connected to 127.0.0.1", 15)
        yield proc
    assert "Traceback" not in proc.output


def test_imu_reads_gravity_in_the_trunk_frame_and_paws_follow_the_legs(server, node, probe):
    topics = Sensors(probe)
    topics.drive_until(STANCE, lambda: at_stance(server), 15, "the mock's legs in the stance pose")
    n = len(topics.contacts)
    probe.spin_until(lambda: len(topics.contacts) > n + 2, 5, "foot_contacts in the stance pose")
    assert pressed(topics.contacts[-1]) == [1.0] * 4
    imu = topics.imu[-1]
    assert imu.header.frame_id == "base_link"
    assert accel(imu) == pytest.approx((0.0, 0.0, G), abs=1e-5)          # +g up at rest (REP 103)
    assert imu.orientation_covariance[0] == -1.0 and imu.angular_velocity_covariance[0] == -1.0   # REP 145
    assert list(imu.linear_acceleration_covariance) == pytest.approx(
        [NOISE ** 2, 0, 0, 0, NOISE ** 2, 0, 0, 0, NOISE ** 2])
    fc = topics.contacts[-1]
    assert list(fc.name) == FEET and fc.header.frame_id == ""
    assert list(fc.velocity) == [] and list(fc.effort) == []
    # nose down by 30 deg: gravity moves onto -x (the forward axis points down), z keeps cos 30
    server.call(lambda s: s.world.set_tilt(0.0, 30.0))
    probe.spin_until(lambda: abs(accel(topics.imu[-1])[0] + G / 2) < 1e-4, 5, "imu x at -g/2")
    assert accel(topics.imu[-1]) == pytest.approx((-G / 2, 0.0, G * math.cos(math.radians(30))), abs=1e-5)
    server.call(lambda s: s.world.set_tilt(-20.0, 0.0))              # right side up, left side down
    probe.spin_until(lambda: accel(topics.imu[-1])[1] < -3.0, 5, "imu y negative")
    assert accel(topics.imu[-1])[1] == pytest.approx(-G * math.sin(math.radians(20)), abs=1e-5)
    # raise the left front leg (J1 swung forward, knee straight): its paw alone is released
    raised = list(STANCE)
    raised[0:3] = [math.radians(90.0), STANCE[1], 0.0]
    topics.drive_until(raised, lambda: pressed(topics.contacts[-1]) == [0.0, 1.0, 1.0, 1.0], 10,
                       "the LF paw released")
    topics.drive_until(STANCE, lambda: pressed(topics.contacts[-1]) == [1.0] * 4, 10, "LF paw pressed again")
    # one message per stream cycle (31.25 Hz), stamped like joint_states
    n0, t0 = len(topics.imu), time.monotonic()
    topics.drive_until(STANCE, lambda: time.monotonic() - t0 > 1.0, 5, "one second")
    rate = (len(topics.imu) - n0) / (time.monotonic() - t0)
    assert 10.0 < rate < 40.0, rate
    stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in topics.states[-20:]}
    assert sum((m.header.stamp.sec, m.header.stamp.nanosec) in stamps for m in topics.imu[-20:]) >= 10
    probe.spin_until(lambda: topics.diag.get("sensor_values_accepted", "0") != "0", 5, "sensor diagnostics")
    assert topics.diag["sensor_values_rejected"] == "0"
    assert node.interrupt() == 0


BAD_LINES = [b"[00000001:accelZ] nan", b"[00000001:accelX] -inf", b"[00000001:accelY] 250.000000",
             b"[00000001:accelZ] heavy", b"[00000001:pawLF] 7.000000", b"[00000001:pawRH] -nan"]


def test_bad_sensor_lines_are_counted_and_rejected_never_published(server, node, probe):
    topics = Sensors(probe)
    topics.drive_until(STANCE, lambda: topics.contacts and pressed(topics.contacts[-1]) == [1.0] * 4
                       and len(topics.imu) > 5, 15, "the stance pose")
    imu_before, contacts_before = len(topics.imu), len(topics.contacts)
    for line in BAD_LINES:
        server.call(lambda s, line=line: s.send_garbage(line))
    topics.drive_until(STANCE, lambda: topics.diag.get("sensor_values_rejected") == str(len(BAD_LINES)), 10,
                       f"{len(BAD_LINES)} rejected sensor values on /diagnostics")
    line = node.wait_for_line("sensor value rejected", 5)
    assert "not published" in line
    # both streams flow on (polled together: the two topics' messages arrive in no fixed order)
    topics.drive_until(STANCE, lambda: len(topics.imu) > imu_before + 20 and len(topics.contacts) > contacts_before
                       + 20, 10, "imu and foot_contacts flowing on")
    assert node.alive()
    # every imu message stayed the level trunk's, every contact message four pressed paws
    assert all(accel(m) == pytest.approx((0.0, 0.0, G), abs=1e-5) for m in topics.imu)
    assert all(pressed(m) == [1.0] * 4 for m in topics.contacts[contacts_before - 1:])
    assert topics.diag["malformed_lines"] == "0"          # counted as sensor rejections, not twice
    assert "pawRH" in topics.diag["last_sensor_rejection"]
    assert node.interrupt() == 0


@pytest.fixture
def both_bridges(server):
    """sim_node under /sim and aibo_node (against the mock) under /aibo, at the same time."""
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-r", "__ns:=/sim"]) as sim, \
            NodeProcess("aibo_bridge", "aibo_node", ["--ros-args", "-r", "__ns:=/aibo",
                                                     "-p", f"port:={server.port}"]) as aibo:
        sim.wait_for_line("sim_node ready", 30)
        aibo.wait_for_line("connected to 127.0.0.1", 15)
        yield sim, aibo


def test_foot_contacts_and_imu_have_the_same_layout_on_both_bridges(both_bridges, probe):
    sim, aibo = Sensors(probe, "/sim"), Sensors(probe, "/aibo")
    aibo.drive_until(STANCE, lambda: aibo.contacts and pressed(aibo.contacts[-1]) == [1.0] * 4
                     and sim.contacts and len(aibo.imu) > 3, 45, "both bridges' foot_contacts, aibo's imu")
    s, a = sim.contacts[-1], aibo.contacts[-1]
    assert list(s.name) == list(a.name) == FEET                      # same names, same (profile leg) order
    assert s.header.frame_id == a.header.frame_id == ""
    assert len(s.position) == len(a.position) == 4
    assert set(s.position) <= {0.0, 1.0} and set(a.position) <= {0.0, 1.0}   # 1 in contact, 0 in the air
    assert list(s.velocity) == list(a.velocity) == []
    # effort: the simulator's normal force per foot; a paw switch measures none, so it is empty (not measured)
    assert len(s.effort) == 4 and list(a.effort) == []
    # imu: sim_node publishes it once the steering work has landed; compare whenever both publish
    if probe.node.count_publishers("/sim/imu") == 0:
        pytest.skip("sim_node publishes no imu on this branch yet: foot_contacts compared, imu not")
    probe.spin_until(lambda: sim.imu, 10, "sim_node's imu")
    si, ai = sim.imu[-1], aibo.imu[-1]
    assert si.header.frame_id == ai.header.frame_id == "base_link"
    assert accel(ai)[2] == pytest.approx(G, abs=1e-3) and 8.0 < accel(si)[2] < 11.5    # +g on z, both
    for msg in (si, ai):
        cov = np.reshape(msg.linear_acceleration_covariance, (3, 3))
        assert np.all(np.diag(cov) > 0) and np.count_nonzero(cov - np.diag(np.diag(cov))) == 0
    assert ai.orientation_covariance[0] == ai.angular_velocity_covariance[0] == -1.0   # no gyro on the ERS-7
    assert si.orientation_covariance[0] > 0 and si.angular_velocity_covariance[0] > 0
