"""cpg_node's realtime_priority: SCHED_FIFO on every thread of the real process (the tick's at the priority, the
rest one below), refused without permission."""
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


def _per_thread(pid: int, read) -> list:
    """read(tid) for each thread of a process (one that ended meanwhile is left out)."""
    out = []
    for tid in os.listdir(f"/proc/{pid}/task"):
        try:
            out.append(read(int(tid)))
        except ProcessLookupError:
            continue
    return out


def _thread_policies(pid: int) -> list[tuple[int, int]]:
    """(policy, priority) of each thread of a process."""
    return _per_thread(pid, lambda tid: (os.sched_getscheduler(tid), os.sched_getparam(tid).sched_priority))


def _thread_cpus(pid: int) -> list[set[int]]:
    return _per_thread(pid, os.sched_getaffinity)


def _policies(pid: int) -> set[tuple[int, int]]:
    """The (policy, priority) pairs a process's threads run with."""
    return set(_thread_policies(pid))


@pytest.mark.skipif(not _PERMITTED, reason="this machine grants no SCHED_FIFO (needs root, CAP_SYS_NICE or rtprio)")
def test_realtime_priority_puts_every_thread_on_sched_fifo_and_diagnostics_say_so(probe):
    proc = start_cpg_node("-p", "realtime_priority:=10")
    try:
        rig = CpgRig(proc, probe)
        proc.wait_for_line("scheduling SCHED_FIFO 10", timeout=20)
        rig.targets.collect(20, timeout=10)   # the tick's thread runs
        policies = _thread_policies(proc.proc.pid)
        # the tick's thread at 10, every other one (the executor's, DDS's: not only the executor) at 9
        assert policies.count((os.SCHED_FIFO, 10)) == 1, policies
        assert set(policies) == {(os.SCHED_FIFO, 10), (os.SCHED_FIFO, 9)} and len(policies) > 3, policies
        probe.spin_until(lambda: rig.latest_diagnostic() is not None, timeout=10, what="/diagnostics")
        d = rig.latest_diagnostic()
        assert d["realtime_scheduling"].startswith("SCHED_FIFO 10 (") and "at 9)" in d["realtime_scheduling"]
        assert "realtime" not in d["message"]
    finally:
        code = proc.interrupt()
    assert code == 0, proc.output[-3000:]


def test_the_default_is_normal_scheduling(probe):
    proc = start_cpg_node()
    try:
        rig = CpgRig(proc, probe)
        probe.spin_until(lambda: rig.latest_diagnostic() is not None, timeout=20, what="/diagnostics")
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
        probe.spin_until(lambda: rig.latest_diagnostic() is not None, timeout=10, what="/diagnostics")
        d = rig.latest_diagnostic()
        assert d["realtime_scheduling"].startswith("refused: SCHED_FIFO 50 not permitted")
        assert d["level"] == bytes([1]) and "realtime scheduling refused" in d["message"]     # WARN
    finally:
        assert proc.interrupt() == 0, proc.output[-3000:]


@pytest.mark.parametrize("parameter, expected", [
    ("realtime_priority:=100", "realtime_priority = 100 is not allowed: expected 0 (off) or a SCHED_FIFO priority "
                               "1..99"),
    ("cpu_affinity:=4096", "cpu_affinity = 4096 is not allowed: expected -1 (any CPU) or one of this process's "
                           "CPUs ["),
])
def test_an_impossible_scheduling_setting_is_a_configuration_error(parameter, expected):
    proc = start_cpg_node("-p", parameter)
    code = proc.proc.wait(30)
    assert code == 2, proc.output[-3000:]
    assert expected in proc.output


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="pinning to one CPU of one is no test")
def test_cpu_affinity_pins_the_tick_thread_alone_and_diagnostics_say_so(probe):
    cpu = max(os.sched_getaffinity(0))
    proc = start_cpg_node("-p", f"cpu_affinity:={cpu}")
    try:
        rig = CpgRig(proc, probe)
        proc.wait_for_line(f"tick on CPU {cpu}", timeout=20)
        rig.targets.collect(20, timeout=10)            # ticking: the thread has pinned itself
        cpus = _thread_cpus(proc.proc.pid)
        assert cpus.count({cpu}) == 1, cpus              # the tick's thread, and no other
        assert any(len(c) > 1 for c in cpus)
        probe.spin_until(lambda: rig.latest_diagnostic() is not None, timeout=10, what="/diagnostics")
        assert rig.latest_diagnostic()["tick_cpu"] == str(cpu)
    finally:
        assert proc.interrupt() == 0, proc.output[-3000:]
