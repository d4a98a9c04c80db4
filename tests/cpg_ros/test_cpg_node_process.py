"""cpg_node as a process: namespace remap, Ctrl-C and external shutdown, simulated time, a bad params file."""
from __future__ import annotations

import math
import signal

import numpy as np
import pytest

from support.cpg_rig import CpgRig, start_cpg_node
from support.cpg_streams import JointStream
from support.rosgraph import Probe

pytestmark = pytest.mark.realtime   # wall-clock rates and schedules: run alone (Makefile)


@pytest.fixture
def probe_node():
    probe = Probe(name="cpg_ros_process_probe")
    yield probe
    probe.close()


def test_namespace_remap_moves_the_whole_interface_and_ctrl_c_exits_0(probe_node):
    proc = start_cpg_node("-r", "__ns:=/robot1", "-p", "rate_hz:=100")
    try:
        rig = CpgRig(proc, probe_node, namespace="/robot1")
        s = rig.targets.collect(20, timeout=10)
        assert s.names == rig.profile.joint_names
        assert probe_node.node.count_publishers("/joint_targets") == 0
        assert probe_node.node.count_publishers("/robot1/joint_targets") == 1
        assert rig.params.get("rate_hz") == 100.0          # the integer from the command line, as a double
        rig.send_gait("trot")
        rig.wait_param("gait", "trot")
        assert rig.trigger("stop").success
        probe_node.spin_until(lambda: (d := rig.latest_diagnostic()) is not None and d["running"] == "false",
                              timeout=5, what="/diagnostics from /robot1/cpg_node")
    finally:
        code = proc.interrupt()
    assert code == 0, proc.output[-3000:]
    assert "Traceback" not in proc.output


def test_external_shutdown_sigterm_exits_0(probe_node):
    with start_cpg_node() as proc:
        proc.wait_for_line("publishing 12 joint targets", timeout=20)
        JointStream(probe_node, "/joint_targets").wait_for(3, timeout=10)
        proc.proc.send_signal(signal.SIGTERM)
        code = proc.proc.wait(10)
    assert code == 0, proc.output[-3000:]
    assert "Traceback" not in proc.output


def test_sim_time_stamps_follow_clock_and_a_stall_is_clamped(probe_node):
    from rosgraph_msgs.msg import Clock

    proc = start_cpg_node("-p", "use_sim_time:=true", "-p", "rate_hz:=100", "-p", "state_rate_hz:=100")
    try:
        proc.wait_for_line("publishing 12 joint targets", timeout=20)
        clock_pub = probe_node.node.create_publisher(Clock, "/clock", 10)
        targets = JointStream(probe_node, "/joint_targets")
        state = JointStream(probe_node, "/cpg/state")
        probe_node.spin_until(lambda: clock_pub.get_subscription_count() > 0, 10, "cpg_node on /clock")

        def tick(t: float) -> None:
            """Advance the simulated clock to t and wait for the target and state stamped t (lock-step).

            The same time is re-sent until they arrive: the very first /clock message can reach a reader that
            has not matched the writer yet, and a repeated time does not make the timer fire again."""
            sec = int(t)
            msg = Clock()
            msg.clock.sec, msg.clock.nanosec = sec, int(round((t - sec) * 1e9))

            def arrived() -> bool:
                return all(stream.count and abs(stream.samples().stamp[-1] - t) < 1e-6 for stream in (targets, state))
            for _ in range(25):
                clock_pub.publish(msg)
                try:
                    probe_node.spin_until(arrived, timeout=0.2, what=f"targets and state stamped {t}")
                    return
                except TimeoutError:
                    continue
            raise TimeoutError(f"no targets and state stamped {t} within 5 s")
        t = 100.0
        tick(t)
        for _ in range(30):
            t += 0.01
            tick(t)
        s = targets.samples()
        assert np.all(np.diff(s.stamp) > 0) and np.allclose(np.diff(s.stamp)[-20:], 0.01, atol=1e-6)
        st = state.samples()
        # One 10 ms simulated step advances the phase by 2 pi f dt (f = 2 Hz): the loop integrates sim time.
        normal = (st.position[-1, 0] - st.position[-2, 0]) % (2 * math.pi)
        assert normal == pytest.approx(2 * math.pi * 2.0 * 0.01, rel=0.05)
        # A 1.1 s stall of the simulator: the network advances by at most max_tick_advance_s (0.05 s), not 1.1 s.
        t += 1.1
        tick(t)
        st = state.samples()
        assert abs(st.stamp[-1] - t) < 1e-6 and abs(st.stamp[-2] - (t - 1.1)) < 1e-6
        jump = (st.position[-1, 0] - st.position[-2, 0]) % (2 * math.pi)
        assert jump == pytest.approx(2 * math.pi * 2.0 * 0.05, rel=0.05)
    finally:
        code = proc.interrupt()
    assert code == 0, proc.output[-3000:]


@pytest.mark.parametrize("args,needle", [
    (("-p", "gait:=gallop"), "gait = 'gallop' is not allowed: expected one of ['walk', 'trot', 'pace', 'bound']"),
    (("-p", "frequency_hz:=.nan"), "frequency_hz = nan is not allowed"),
    (("-p", "rate_hz:=5000.0"), "rate_hz = 5000.0 is not allowed: expected a finite number in [10, 1000] Hz"),
])
def test_a_bad_startup_parameter_exits_2_with_the_reason(args, needle):
    with start_cpg_node(*args) as proc:
        code = proc.proc.wait(40)
    assert code == 2, proc.output[-3000:]
    assert needle in proc.output
    assert "Traceback" not in proc.output


def test_shutdown_during_a_1khz_publish_is_still_clean():
    """At 1 kHz a signal often lands while a callback publishes (the context is invalid then): still exit 0."""
    for k in range(8):
        with start_cpg_node("-p", "rate_hz:=1000") as proc:
            proc.wait_for_line("publishing 12 joint targets", timeout=20)
            if k % 2:
                proc.proc.send_signal(signal.SIGTERM)
                code = proc.proc.wait(10)
            else:
                code = proc.interrupt()
        assert code == 0 and "Traceback" not in proc.output, proc.output[-3000:]
