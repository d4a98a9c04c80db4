"""Swapping bridges behind one running CPG node: sim_node first, then aibo_node + mock_urbi_server.

One cpg_node runs through the whole test, untouched. Behind it we run the PyBullet bridge, stop it, and start the
URBI bridge against the mock server; both must track the same targets on the same topic names and types.
"""
from __future__ import annotations

import numpy as np
import pytest
from sensor_msgs.msg import JointState

from cpg_core import load_robot_profile
from support.processes import NodeProcess
from ros2_commands import Ros2Cli

pytestmark = [pytest.mark.ros, pytest.mark.realtime]

BRIDGE_TOPICS = {"/joint_targets": "sensor_msgs/msg/JointState", "/joint_states": "sensor_msgs/msg/JointState",
                 "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray"}


class Recorder:
    def __init__(self, probe, topic: str) -> None:
        self.t: list[float] = []
        self.q: list[np.ndarray] = []
        self.names: list[str] = []
        probe.node.create_subscription(JointState, topic, self._on, 50)

    def _on(self, msg: JointState) -> None:
        self.names = list(msg.name)
        self.t.append(msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec)
        self.q.append(np.asarray(msg.position))

    def clear(self) -> None:
        self.t.clear()
        self.q.clear()


def best_lag_correlation(t_meas, q_meas, t_tgt, q_tgt, max_lag_s: float = 0.25) -> float:
    """Correlation of a measured joint with its target shifted by the lag (0..max_lag_s) that fits best."""
    best = -1.0
    for lag in np.arange(0.0, max_lag_s + 1e-9, 0.005):
        target = np.interp(np.asarray(t_meas) - lag, t_tgt, q_tgt)
        if np.std(target) > 1e-6 and np.std(q_meas) > 1e-6:
            best = max(best, float(np.corrcoef(target, q_meas)[0, 1]))
    return best


WINDOW_S = 1.0   # one cycle of the 1 Hz trot below


def tracking(targets: Recorder, states: Recorder, names: tuple[str, ...]) -> dict[str, float]:
    """Per joint, the median over 1 s windows of the best-lag correlation with the target.

    Windowed because this VM stalls a process for tens of milliseconds: the wall-clock simulator then drops its
    backlog, which warps one window's timing (a knee once scored 0.33 over the whole record), while a joint the
    bridge does not drive scores ~0 in every window.
    """
    t_tgt, q_tgt = np.asarray(targets.t), np.vstack(targets.q)
    order = [states.names.index(n) for n in names]
    t_meas, q_meas = np.asarray(states.t), np.vstack(states.q)[:, order]
    start, end = t_tgt[0] + 0.3, min(t_tgt[-1], t_meas[-1])
    edges = np.arange(start, end - 0.5 * WINDOW_S, WINDOW_S)
    windows = [(t_meas >= a) & (t_meas < min(a + WINDOW_S, end)) for a in edges]
    windows = [w for w in windows if w.sum() >= 10] or [(t_meas > start) & (t_meas < end)]
    return {n: float(np.median([best_lag_correlation(t_meas[w], q_meas[w, j], t_tgt, q_tgt[:, j])
                                for w in windows])) for j, n in enumerate(names)}


def topic_types(probe) -> dict[str, str]:
    return {name: types[0] for name, types in probe.node.get_topic_names_and_types()}


def publishers_of(probe, topic: str) -> set[str]:
    return {info.node_name for info in probe.node.get_publishers_info_by_topic(topic)}


def collect(probe, states: Recorder, targets: Recorder, n: int, what: str) -> None:
    """Let the bridge settle for a second of targets, then record n joint states."""
    targets.clear()
    probe.spin_until(lambda: len(targets.t) >= 200, 30, "a second of joint targets")
    states.clear()
    targets.clear()
    probe.spin_until(lambda: len(states.t) >= n and len(targets.t) > 0, 30, what)


def test_one_cpg_node_drives_sim_then_aibo(probe):
    names = load_robot_profile("aibo_ers7").joint_names
    targets, states = Recorder(probe, "/joint_targets"), Recorder(probe, "/joint_states")
    cli = Ros2Cli(probe.node, probe.executor)
    with NodeProcess("cpg_ros", "cpg_node", []) as cpg:
        probe.spin_until(lambda: len(targets.t) > 10, 30, "joint_targets from cpg_node")
        # A gentle trot that the ERS-7's speed-limited servos can follow in full, so tracking is judged fairly.
        for line in ('ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: trot}"',
                     'ros2 topic pub --once /cpg/frequency std_msgs/msg/Float64 "{data: 1.0}"',
                     'ros2 topic pub --once /cpg/amplitude std_msgs/msg/Float64 "{data: 0.6}"'):
            assert cli.run(line).ok

        # 1) The simulated robot.
        with NodeProcess("sim_bridge", "sim_node", []) as sim:
            probe.spin_until(lambda: "sim_node" in publishers_of(probe, "/joint_states"), 30, "sim_node publishing")
            collect(probe, states, targets, 1000, "1000 joint states (5 s) from sim_node")
            sim_types = {k: v for k, v in topic_types(probe).items() if k in BRIDGE_TOPICS}
            sim_tracking = tracking(targets, states, names)
            assert sim.interrupt() == 0, sim.output[-2000:]
        probe.spin_until(lambda: "sim_node" not in publishers_of(probe, "/joint_states"), 15, "sim_node gone")

        # 2) The real-robot bridge against the mock URBI server; cpg_node has not been touched.
        with NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0"]) as mock:
            port = int(mock.wait_for_line("mock_urbi_server listening on", 20).rsplit(":", 1)[1])
            with NodeProcess("aibo_bridge", "aibo_node", ["--ros-args", "-p", f"port:={port}"]) as aibo:
                probe.spin_until(lambda: "aibo_node" in publishers_of(probe, "/joint_states"), 30,
                                 "aibo_node publishing")
                collect(probe, states, targets, 130, "130 joint states (4 s) from aibo_node")
                aibo_types = {k: v for k, v in topic_types(probe).items() if k in BRIDGE_TOPICS}
                aibo_tracking = tracking(targets, states, names)
                assert aibo.interrupt() == 0, aibo.output[-2000:]
        assert cpg.alive(), "the CPG node must run through the swap"
        assert cpg.interrupt() == 0

    assert sim_types == aibo_types == BRIDGE_TOPICS
    # Both bridges follow the same targets: every joint's measured angle correlates with its (lagged) target.
    # (Simulated J1 joints carry the body's weight and lag most: their bar is lower than the typical joint's.)
    for label, result in (("sim_node", sim_tracking), ("aibo_node", aibo_tracking)):
        worst = min(result, key=result.get)
        assert result[worst] > 0.5, f"{label}: {worst} does not track its target (correlation {result[worst]:.2f})"
        # 0.8: the knees are commanded above max_velocity (raw targets) and the real-time sim lags on a slow day
        # (median 0.90 seen); a bridge that does not drive the joints gives ~0
        assert np.median(list(result.values())) > 0.8, f"{label}: joints do not track their targets: {result}"
