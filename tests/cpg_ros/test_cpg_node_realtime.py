"""cpg_node's realtime_priority: SCHED_FIFO on every thread of the real process, refused without permission."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from support.cpg_rig import CpgRig, start_cpg_node

# May this machine grant SCHED_FIFO at all? (root, CAP_SYS_NICE or an rtprio limit; asked in a child process)
_PERMITTED = subprocess.run([sys.executable, "-c", "import os; os.sched_setscheduler(0, os.SCHED_FIFO, "
                             "os.sched_param(1))"], capture_output=True).returncode == 0


def _policies(pid: int) -> set[tuple[int, int]]:
    """(policy, priority) of every thread of a process."""
    out = set()
    for tid in os.listdir(f"/proc/{pid}/task"):
        try:
            out.add((os.sched_getscheduler(int(tid)), os.sched_getparam(int(tid)).sched_priority))
        except ProcessLookupError:
            continue
    return out


@pytest.mark.skipif(not _PERMITTED, reason="this machine grants no SCHED_FIFO (needs root, CAP_SYS_NICE or rtprio)")
def test_realtime_priority_puts_every_thread_on_sched_fifo_and_diagnostics_say_so(probe):
    proc = start_cpg_node("-p", "realtime_priority:=10")
    try:
        rig = CpgRig(proc, probe)
        proc.wait_for_line("scheduling SCHED_FIFO 10", timeout=20)
        assert _policies(proc.proc.pid) == {(os.SCHED_FIFO, 10)}       # DDS threads too, not only the executor
        probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None, timeout=10, what="/diagnostics")
        d = rig.latest_diagnostic()
        assert d["realtime_scheduling"].startswith("SCHED_FIFO 10 (") and "realtime" not in d["message"]
        rig.targets.collect(20, timeout=10)
    finally:
        code = proc.interrupt()
    assert code == 0, proc.output[-3000:]


def test_the_default_is_normal_scheduling(probe):
    proc = start_cpg_node()
    try:
        rig = CpgRig(proc, probe)
        probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None, timeout=20, what="/diagnostics")
        assert rig.latest_diagnostic()["realtime_scheduling"] == "off"
        assert {policy for policy, _ in _policies(proc.proc.pid)} == {os.SCHED_OTHER}
    finally:
        assert proc.interrupt() == 0, proc.output[-3000:]


@pytest.mark.skipif(shutil.which("setpriv") is None, reason="needs util-linux setpriv to withhold CAP_SYS_NICE")
def test_refused_realtime_is_a_warning_and_the_node_runs_on(probe):
    # setpriv --bounding-set=-sys_nice: even root may not ask for SCHED_FIFO (as an ordinary user on a laptop)
    proc = start_cpg_node("-p", "realtime_priority:=50", prefix=("setpriv", "--bounding-set=-sys_nice"))
    try:
        rig = CpgRig(proc, probe)
        line = proc.wait_for_line("realtime_priority 50", timeout=20)
        assert "not permitted" in line and "rtprio" in line and "normal scheduling" in line
        rig.targets.collect(20, timeout=10)
        probe.spin_until(lambda: (d := rig.latest_diagnostic()) is not None, timeout=10, what="/diagnostics")
        d = rig.latest_diagnostic()
        assert d["realtime_scheduling"].startswith("refused: SCHED_FIFO 50 not permitted")
        assert d["level"] == bytes([1]) and "realtime scheduling refused" in d["message"]     # WARN
    finally:
        assert proc.interrupt() == 0, proc.output[-3000:]


def test_an_out_of_range_priority_is_a_configuration_error():
    proc = start_cpg_node("-p", "realtime_priority:=100")
    code = proc.proc.wait(30)
    assert code == 2, proc.output[-3000:]
    assert "realtime_priority = 100 is not allowed: expected 0 (off) or a SCHED_FIFO priority 1..99" in proc.output
