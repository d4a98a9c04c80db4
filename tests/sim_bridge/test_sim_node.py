"""sim_node as a real process over DDS: states follow targets by name, bad input is refused, watchdog, reset, /clock.

One real-time sim_node serves most tests (module fixture); sim-time mode and bad parameters get their own process.
"""
from __future__ import annotations

import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile
from support.processes import NodeProcess

PROFILE = load_robot_profile("aibo_ers7")
NAMES = list(PROFILE.joint_names)
FEET = ["lf_foot", "rf_foot", "rh_foot", "lh_foot"]
WATCHDOG_S = 0.3
TRACK_TOL = 0.03  # rad: the servo settles well inside this within a second (measured error ~0.002 rad)

pytestmark = pytest.mark.timeout(60)


@pytest.fixture(scope="module")
def sim():
    """One real-time sim_node: short watchdog, 10 Hz diagnostics, so the tests need not wait long. Its
    behind-the-wall-clock warning is off: these tests judge the watchdog's level on a machine that may be busy."""
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-p", f"watchdog_timeout_s:={WATCHDOG_S}",
                                                 "-p", "diagnostics_period_s:=0.1",
                                                 "-p", "warn_real_time_factor_below:=0.0"]) as proc:
        proc.wait_for_line("sim_node ready", timeout=30)
        yield proc


class Graph:
    """The test's view of sim_node: the latest joint_states/odom/foot_contacts/diagnostics, a targets publisher."""

    def __init__(self, probe, sim: NodeProcess) -> None:
        self.probe = probe
        self.sim = sim
        node = probe.node
        self.last: dict[str, object] = {}
        self.count = {"joint_states": 0, "odom": 0, "foot_contacts": 0, "diagnostics": 0}
        for topic, kind in (("joint_states", JointState), ("odom", Odometry), ("foot_contacts", JointState),
                            ("/diagnostics", DiagnosticArray)):
            node.create_subscription(kind, topic, self._keeper(topic.lstrip("/")), 10)
        self.pub = node.create_publisher(JointState, "joint_targets", 10)
        self.spin_until(lambda: "joint_states" in self.last and "diagnostics" in self.last, 20,
                        "sim_node's joint_states and diagnostics")
        self.spin_until(lambda: self.pub.get_subscription_count() > 0, 10, "sim_node subscribed to joint_targets")

    def spin_until(self, condition, timeout: float, what: str) -> None:
        """The probe's spin_until; a timeout says whether the module's sim_node still runs, and what it printed."""
        try:
            self.probe.spin_until(condition, timeout, what)
        except TimeoutError as exc:
            state = "running" if self.sim.alive() else f"exited {self.sim.proc.returncode}"
            raise TimeoutError(f"{exc}; sim_node {state}, its output ends:\n{self.sim.output[-3000:]}") from None

    def _keeper(self, key):
        def keep(msg):
            self.last[key] = msg
            self.count[key] += 1
        return keep

    def measured(self) -> dict[str, float]:
        js = self.last["joint_states"]
        return dict(zip(js.name, js.position))

    def diag(self) -> dict[str, str]:
        status = self.last["diagnostics"].status[0]
        values = {kv.key: kv.value for kv in status.values}
        values["_level"] = int.from_bytes(status.level, "little") if isinstance(status.level, bytes) else status.level
        values["_message"] = status.message
        return values

    def fresh_diag(self) -> dict[str, str]:
        """Diagnostics published after now (so they reflect what the test just did)."""
        n = self.count["diagnostics"]
        self.spin_until(lambda: self.count["diagnostics"] >= n + 2, 5, "two new /diagnostics messages")
        return self.diag()

    def wait_diag(self, condition, what: str, timeout: float = 5.0) -> dict[str, str]:
        """Spin until the latest diagnostics satisfy `condition`; return them."""
        self.spin_until(lambda: condition(self.diag()), timeout, what)
        return self.diag()

    def send(self, names, positions) -> None:
        msg = JointState()
        msg.header.stamp = self.probe.node.get_clock().now().to_msg()
        msg.name = list(names)
        msg.position = [float(p) for p in positions]
        self.pub.publish(msg)

    def wait_tracking(self, targets: dict[str, float], what: str, timeout: float = 5.0) -> None:
        def close() -> bool:
            m = self.measured()
            return all(abs(m[n] - v) < TRACK_TOL for n, v in targets.items())
        self.spin_until(close, timeout, what)


@pytest.fixture
def graph(sim, probe):
    return Graph(probe, sim)


def start_pose() -> np.ndarray:
    """A pose well inside the limits, near the simulator's standing pose (j2 8 deg, knee 30 deg)."""
    return np.tile(np.radians([0.0, 8.0, 30.0]), 4)


def test_publishes_joint_states_odom_and_contacts(graph):
    graph.spin_until(lambda: all(graph.count[k] > 5 for k in ("joint_states", "odom", "foot_contacts")),
                     10, "a stream of joint_states, odom and foot_contacts")
    js = graph.last["joint_states"]
    assert list(js.name) == NAMES
    assert len(js.position) == len(js.velocity) == len(js.effort) == 12
    assert all(math.isfinite(v) for v in (*js.position, *js.velocity, *js.effort))
    odom = graph.last["odom"]
    assert (odom.header.frame_id, odom.child_frame_id) == ("odom", "base_link")
    q = odom.pose.pose.orientation
    assert math.isclose(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2, 1.0, rel_tol=1e-6)
    assert 0.05 < odom.pose.pose.position.z < 0.3          # the trunk stands above the floor
    fc = graph.last["foot_contacts"]
    assert list(fc.name) == FEET
    assert all(p in (0.0, 1.0) for p in fc.position) and len(fc.effort) == 4
    # Standing still: the feet are down (one may chatter off the floor for a step) and carry the weight.
    assert sum(fc.position) >= 3 and sum(fc.effort) > 3.0
    assert all(f > 0 for f, c in zip(fc.effort, fc.position) if c == 1.0)


def test_joint_states_follow_targets_by_name(graph):
    pose = start_pose() + np.tile([0.25, 0.1, 0.4], 4)
    order = NAMES[::-1]  # reversed: only the names say which value is whose
    graph.send(order, [pose[NAMES.index(n)] for n in order])
    # The diagnostics window that saw the message reports its receive->applied and stamp->applied latency.
    diag = graph.wait_diag(lambda d: "receive_to_apply_p50_ms" in d, "latency of the applied targets in diagnostics")
    assert 0 <= float(diag["receive_to_apply_p50_ms"]) < 1000 and "stamp_to_apply_p50_ms" in diag
    assert float(diag["physics_dt_s"]) == pytest.approx(load_yaml("sim_physics.yaml")["physics"]["timestep_s"])
    graph.wait_tracking(dict(zip(NAMES, pose)), "measured joints at the targets (sent in reversed order)")
    # A message naming one joint moves only that joint; the others keep their targets.
    graph.send(["rf_j3_knee"], [1.2])
    graph.wait_tracking({"rf_j3_knee": 1.2, **{n: v for n, v in zip(NAMES, pose) if n != "rf_j3_knee"}},
                        "rf knee at 1.2 rad, every other joint where it was")


def test_bad_targets_are_rejected_and_previous_targets_kept(sim, graph):
    pose = start_pose() + np.tile([-0.2, 0.05, 0.2], 4)
    graph.send(NAMES, pose)
    held = dict(zip(NAMES, pose))
    graph.wait_tracking(held, "joints at the good targets")
    before = graph.fresh_diag()

    graph.send(NAMES, pose[:11])                                   # 12 names, 11 positions
    sim.wait_for_line(lambda s: "rejected joint_targets" in s and "12 names but 11 positions" in s, 5)
    bad = pose.copy()
    bad[4] = float("nan")
    graph.send(NAMES, bad)
    sim.wait_for_line(lambda s: "rejected joint_targets" in s and "'rf_j2_abductor' = nan" in s, 5)
    bad[4] = float("inf")
    graph.send(NAMES, bad)        # same kind as the NaN: may fall in the log throttle, but is always counted
    graph.send(NAMES + ["tail_pan"], list(pose) + [3.0])          # unknown name: ignored, the rest applied
    sim.wait_for_line(lambda s: "unknown joint 'tail_pan'" in s, 5)

    after = graph.wait_diag(lambda d: int(d["rejected_total"]) >= int(before["rejected_total"]) + 3
                            and "tail_pan" in d["unknown_joint_names"], "the rejections counted in diagnostics")
    assert sim.alive()
    assert int(after["rejected_total"]) == int(before["rejected_total"]) + 3
    assert int(after["rejected_length"]) >= 1 and int(after["rejected_non_finite"]) >= 2
    assert "tail_pan" in after["unknown_joint_names"]
    graph.probe.spin_for(0.3)  # a measurement window: the joints must still be at the good targets
    m = graph.measured()
    assert all(abs(m[n] - v) < TRACK_TOL for n, v in held.items()), "bad messages changed the motion"
    assert all(math.isfinite(v) for v in m.values())


def test_targets_beyond_limits_are_clamped_and_counted(graph):
    knee = PROFILE.index("lf_j3_knee")
    upper = float(PROFILE.upper[knee])
    before = graph.fresh_diag()
    pose = start_pose()
    pose[knee] = upper + 1.0
    graph.send(NAMES, pose)
    after = graph.wait_diag(lambda d: int(d["clamped_joints_total"]) > int(before["clamped_joints_total"]),
                            "the clamped joint counted in diagnostics")
    assert int(after["clamped_joints_total"]) == int(before["clamped_joints_total"]) + 1
    assert int(after["clamped_joints_last"]) == 1
    graph.spin_until(lambda: graph.measured()["lf_j3_knee"] > upper - 0.1, 5, "lf knee near its upper limit")
    graph.probe.spin_for(0.3)
    assert graph.measured()["lf_j3_knee"] <= upper + 0.02


def test_watchdog_reports_stale_targets_and_recovers(sim, graph):
    pose = start_pose()
    deadline = time.monotonic() + 5
    # While targets stream in, diagnostics say OK / not stale.
    while True:
        graph.send(NAMES, pose)
        graph.probe.spin_for(0.05)
        if graph.count["diagnostics"] and graph.diag()["targets_stale"] == "false":
            break
        assert time.monotonic() < deadline, f"diagnostics never reported fresh targets: {graph.diag()}"
    assert graph.diag()["_level"] == 0
    # Silence: stale after the watchdog timeout, with a log line; the last targets are held.
    graph.spin_until(lambda: graph.diag()["targets_stale"] == "true", 5, "targets_stale = true")
    stale = graph.diag()
    assert stale["_level"] == 1 and "stale" in stale["_message"]
    assert float(stale["seconds_since_last_target"]) > WATCHDOG_S
    sim.wait_for_line("no joint_targets for 0.3 s: holding the last targets", 5)
    graph.wait_tracking(dict(zip(NAMES, pose)), "joints holding the last targets while stale")
    # Targets return: fresh again.
    graph.send(NAMES, pose)
    sim.wait_for_line("joint_targets resumed", 5)


def test_reset_service_returns_to_start_pose(graph):
    probe = graph.probe
    client = probe.node.create_client(Trigger, "reset")
    first = probe.call(client, Trigger.Request())
    assert first.success, first.message
    probe.spin_for(0.3)
    home = graph.measured()
    graph.send(NAMES, start_pose() + np.tile([0.4, 0.3, 0.6], 4))
    graph.spin_until(lambda: abs(graph.measured()["lf_j1_rotator"] - home["lf_j1_rotator"]) > 0.3, 5,
                     "the robot moved away from the start pose")
    reply = probe.call(client, Trigger.Request())
    assert reply.success and "start pose" in reply.message
    graph.wait_tracking(home, "joints back at the start pose after reset")
    odom = graph.last["odom"].pose.pose.position
    assert abs(odom.x) < 0.02 and abs(odom.y) < 0.02


def _sim_time_node(args=()):
    return NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-p", "sim_time:=true", *args])


def test_sim_time_publishes_clock_and_ctrl_c_exits_0(probe):
    clocks: list[tuple[float, float]] = []
    stamps: list[float] = []
    probe.node.create_subscription(Clock, "/clock", lambda m: clocks.append(
        (time.monotonic(), m.clock.sec + 1e-9 * m.clock.nanosec)), 10)
    # In a namespace of its own: the module's real-time sim_node is still running (its /clock-free topics).
    probe.node.create_subscription(JointState, "/simtime/joint_states", lambda m: stamps.append(
        m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec), 10)
    with _sim_time_node(["-p", "real_time_factor:=2.0", "-r", "__ns:=/simtime"]) as proc:
        proc.wait_for_line("sim_node ready", timeout=30)
        probe.spin_until(lambda: len(clocks) > 20 and stamps, 20, "/clock and joint_states in sim time")
        first = clocks[-1]
        probe.spin_for(1.5)  # measurement window
        last = clocks[-1]
        sim_s, wall_s = last[1] - first[1], last[0] - first[0]
        assert all(b[1] > a[1] for a, b in zip(clocks, clocks[1:])), "/clock must only move forward"
        # Simulated time, from 0: stamps are small numbers of seconds, not the epoch.
        assert 0 < stamps[-1] < 1000
        # The achieved speed depends on the machine's load (bench_sim_ros measures it); here: the clock runs.
        assert sim_s > 0.25 * wall_s, f"asked for 2x real time, got {sim_s:.2f} sim s in {wall_s:.2f} wall s"
        code = proc.interrupt()
    assert code == 0, proc.output
    assert "Traceback" not in proc.output


@pytest.mark.parametrize("setting, error", [
    ("real_time_factor:=3.0", "real_time_factor = 3.0 is not allowed: expected 1.0 in real-time mode"),
    ("state_rate_hz:=300", "state_rate_hz = 300.0 is not allowed: expected the physics rate 1000 Hz divided by"),
    ("gui:=1", "gui = "),
])
def test_bad_parameter_is_reported_and_exits_nonzero(setting, error):
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args", "-p", setting]) as proc:
        proc.wait_for_line(error, timeout=20)
        assert proc.proc.wait(10) == 2
    assert "Traceback" not in proc.output


def test_ctrl_c_exits_0_without_traceback(sim, graph):
    graph.send(NAMES, start_pose())
    graph.probe.spin_for(0.1)
    assert sim.interrupt() == 0, sim.output
    assert "Traceback" not in sim.output
