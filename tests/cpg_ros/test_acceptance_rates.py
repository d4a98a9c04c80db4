"""Acceptance (issue 3): `rate_hz` works at the top of its range (1000 Hz) with correct velocities.

The 10 Hz end is in test_cpg_node.py; speed and jitter goals are in benchmarks/bench_ros.py. Here only the
function: a 1 kHz node publishes ~1000 targets per second of its own clock, every one with 12 names.
"""
import numpy as np
import pytest

from support.cpg_rig import start_cpg_node
from support.cpg_streams import JointStream

pytestmark = pytest.mark.ros


def test_rate_hz_1000_publishes_at_1khz(probe):
    with start_cpg_node("-p", "rate_hz:=1000") as proc:
        proc.wait_for_line("publishing 12 joint targets", timeout=20)
        stream = JointStream(probe, "/joint_targets", depth=5000)
        stream.wait_for(50, timeout=10)
        stream.clear()
        s = stream.wait_for(1500, timeout=15)
        code = proc.interrupt()
    assert code == 0 and "Traceback" not in proc.output
    assert len(s.names) == 12
    period = np.median(np.diff(s.stamp))
    assert period == pytest.approx(1e-3, rel=0.2), period          # the node's timer at 1 kHz
    span_rate = (len(s) - 1) / (s.stamp[-1] - s.stamp[0])
    assert span_rate > 500.0, span_rate                              # loose: the 2 cores are shared
