"""The issue's main ROS test: sim_node and cpg_node as separate processes over DDS.

The measured joint states follow cpg_node's targets (by name), and in trot the trunk moves forward (odom x grows),
in real time and in simulated time faster than real time. The mapping is the simulator's declared walking default
(config/sim_physics.yaml, runner.mapping), passed to cpg_node's `mapping` parameter.
"""
from __future__ import annotations

import os
import time

import numpy as np
import pytest
from nav_msgs.msg import Odometry

from cpg_core.config import load_yaml
from support.cpg_streams import JointStream, Samples
from support.processes import NodeProcess

pytestmark = [pytest.mark.timeout(90), pytest.mark.realtime]

# SIM_TEST_MAPPING overrides the mapping (e.g. to compare mapping profiles); the default is the declared one.
WALKING_MAPPING = os.environ.get("SIM_TEST_MAPPING") or load_yaml("sim_physics.yaml")["runner"]["mapping"]
WARMUP_S = 2.0          # start-up and gait settling, not judged
WINDOW_S = 5.0          # judged (simulated seconds)
MAX_LAG_S = 0.15        # servo lag allowed between a target and the measured joint
MIN_CORRELATION = 0.5   # a bridge that does not drive the joints gives ~0; how well they track: benchmarks (sim_ros)
                        # the saturated servo traces a triangle that correlates ~0.8 with the sine; not following ~0
HELD_TOLERANCE_RAD = 0.1  # a held joint (constant target) stays this close to it while the legs swing
MIN_FORWARD_M = 0.25    # trunk progress in the window (0.05 m/s; measured 0.9-1.5 m with sim_tuned)


def tracking(targets: Samples, measured: Samples) -> dict[str, tuple[float, float]]:
    """Per joint (by name): best correlation of measured vs target over lags 0..MAX_LAG_S, and that lag."""
    result = {}
    lags = np.arange(0.0, MAX_LAG_S + 1e-9, 0.005)
    for j, name in enumerate(targets.names):
        m = measured.position[:, measured.names.index(name)]
        best = (-2.0, 0.0)
        for lag in lags:
            t = targets.stamp + lag
            ok = (t >= measured.stamp[0]) & (t <= measured.stamp[-1])
            if ok.sum() < 20:
                continue
            x, y = targets.position[ok, j], np.interp(t[ok], measured.stamp, m)
            if np.std(x) < 1e-6 or np.std(y) < 1e-6:
                continue
            best = max(best, (float(np.corrcoef(x, y)[0, 1]), float(lag)))
        result[name] = best
    return result


def every(period_s: float, condition):
    """`condition`, evaluated at most every period_s (it copies whole recordings; the probe must keep draining)."""
    last = [float("-inf")]

    def throttled() -> bool:
        now = time.monotonic()
        if now - last[0] < period_s:
            return False
        last[0] = now
        return condition()
    return throttled


def run_trot(probe, sim_args=(), cpg_args=(), mapping: str = WALKING_MAPPING
             ) -> tuple[Samples, Samples, list[tuple[float, float]]]:
    odom: list[tuple[float, float]] = []
    with NodeProcess("sim_bridge", "sim_node", ["--ros-args", *sim_args]) as sim, \
            NodeProcess("cpg_ros", "cpg_node", ["--ros-args", "-p", "gait:=trot", "-p",
                                                f"mapping:={mapping}", *cpg_args]) as cpg:
        sim.wait_for_line("sim_node ready", timeout=30)
        cpg.wait_for_line("publishing", timeout=30)
        targets = JointStream(probe, "joint_targets", depth=2000)
        measured = JointStream(probe, "joint_states", depth=2000)
        probe.node.create_subscription(Odometry, "odom", lambda m: odom.append(
            (m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec, m.pose.pose.position.x)), 100)
        probe.spin_until(lambda: targets.count > 0 and measured.count > 0 and odom, 20,
                         "joint_targets, joint_states and odom")
        # Wait for the judged window in the graph's own time base (sim time or wall time: the stamps), on every
        # stream (the probe may drain one queue ahead of another).
        start = odom[-1][0] + WARMUP_S
        end = start + WINDOW_S
        probe.spin_until(lambda: odom[-1][0] >= end, 60, "the judged window on odom")
        probe.spin_until(every(0.25, lambda: min(targets.samples().stamp[-1], measured.samples().stamp[-1]) >= end),
                         20, "the judged window on joint_targets and joint_states")
        assert sim.alive() and cpg.alive(), sim.output[-2000:] + cpg.output[-2000:]
        assert sim.interrupt() == 0 and cpg.interrupt() == 0
    t, m = targets.samples(), measured.samples()
    keep_t, keep_m = t.stamp >= start, m.stamp >= start

    def cut(s: Samples, keep) -> Samples:
        return Samples(s.names, s.recv[keep], s.stamp[keep], s.position[keep], s.velocity[keep], s.effort[keep])
    return cut(t, keep_t), cut(m, keep_m), [o for o in odom if o[0] >= start]


def check_trot(targets: Samples, measured: Samples, odom, mapping: str = WALKING_MAPPING) -> None:
    assert set(targets.names) == set(measured.names) and len(targets.names) == 12
    fit = tracking(targets, measured)
    # A joint the mapping holds (the A1's abduction: gain 0) has no swing to correlate: it must stay at its target.
    held = {n: j for j, n in enumerate(targets.names) if np.ptp(targets.position[:, j]) < 1e-9}
    for name, j in held.items():
        off = np.abs(measured.position[:, measured.names.index(name)] - targets.position[0, j]).max()
        assert off < HELD_TOLERANCE_RAD, f"{name} held at {targets.position[0, j]:.3f} rad but {off:.3f} rad off"
    poor = {n: c for n, c in fit.items() if c[0] < MIN_CORRELATION and n not in held}
    assert not poor, f"joints not following their targets (correlation, lag s): {poor}; all: {fit}"
    progress = odom[-1][1] - odom[0][1]
    assert progress > MIN_FORWARD_M, (f"trunk moved {progress:+.3f} m in x in {odom[-1][0] - odom[0][0]:.1f} s of "
                                      f"trot with mapping {mapping!r}: expected forward > {MIN_FORWARD_M} m")


def test_trot_in_real_time_follows_targets_and_moves_forward(probe):
    check_trot(*run_trot(probe))


def test_trot_on_the_simulated_clock_at_2x(probe):
    """sim_node publishes /clock, asked for 2x real time; cpg_node runs on it with use_sim_time.

    The achieved speed depends on the machine's load (benchmarks measure it); here the graph must work on the
    simulated clock: stamps from 0, targets followed, forward progress.
    """
    targets, measured, odom = run_trot(probe, ["-p", "sim_time:=true", "-p", "real_time_factor:=2.0",
                                               "-p", "state_rate_hz:=100.0"],
                                       ["-p", "use_sim_time:=true"])
    assert odom[-1][0] < 1000, "stamps should be simulated time from 0, not the epoch"
    assert targets.stamp[-1] < 1000, "cpg_node should stamp its targets with the simulated clock"
    check_trot(targets, measured, odom)


def test_the_a1_trots_forward_with_profile_a1(probe):
    """The same two nodes with `profile:=a1` (issue 14): sim_node loads pybullet_data's A1 and cpg_node drives its
    joints, by the URDF's names, with the A1's foot-path mapping (abduction-first inverse kinematics in the node);
    on the simulated clock (a loaded machine slows it only). At amplitude 0.7 (about 0.8 m/s): at 1.0 the A1 trots
    about 1.5 m/s, and through ROS it tipped over in its first 3 s in 5 of 27 starts (2026-12-25; 0 of 17 seeds
    sans-ROS, 0 of 10 ROS starts at 0.7), which made this test fail about one run in five (README "More robots")."""
    targets, measured, odom = run_trot(probe, ["-p", "profile:=a1", "-p", "sim_time:=true"],
                                       ["-p", "profile:=a1", "-p", "use_sim_time:=true", "-p", "amplitude:=0.7"],
                                       mapping="a1_feet")
    assert "FL_upper_joint" in targets.names and "FL_upper_joint" in measured.names
    check_trot(targets, measured, odom, mapping="a1_feet")


def test_the_foot_path_mapping_trots_forward_through_ros(probe):
    """cpg_node with the foot-path mapping `sim_feet` (inverse kinematics in the node, cpg_core.foot_path) behind
    sim_node, on the simulated clock: the bridge cannot tell it from a joint mapping, and the robot trots forward."""
    targets, measured, odom = run_trot(probe, ["-p", "sim_time:=true"], ["-p", "use_sim_time:=true"],
                                       mapping="sim_feet")
    check_trot(targets, measured, odom, mapping="sim_feet")
