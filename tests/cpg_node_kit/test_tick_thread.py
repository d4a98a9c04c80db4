"""cpg_node_kit.tick_thread: the control loop's own thread, its lock with the executor's callbacks, its failure
path. Synchronised with events and polls with a deadline, never with sleeps; no timing goal (bench_ros, soak)."""
from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import pytest

from cpg_core.errors import CpgConfigError
from cpg_node_kit.tick_thread import TickThread


def wait_until(condition, timeout_s: float = 10.0, what: str = "") -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.001)


def test_ticks_until_stopped_and_not_after():
    ticks: list[float] = []
    loop = TickThread(0.001, lambda: ticks.append(time.monotonic()), on_error=pytest.fail)
    loop.start()
    wait_until(lambda: len(ticks) >= 20, what="20 ticks")
    loop.stop()
    assert not loop._thread.is_alive()          # joined: no tick can follow


def test_a_tick_that_raises_ends_the_loop_and_is_reported():
    errors: list[BaseException] = []
    calls = []

    def tick() -> None:
        calls.append(1)
        if len(calls) == 3:
            raise RuntimeError("bug in the tick")
    loop = TickThread(0.001, tick, on_error=errors.append)
    loop.start()
    wait_until(lambda: errors, what="the error report")
    assert isinstance(errors[0], RuntimeError) and str(errors[0]) == "bug in the tick" and len(calls) == 3
    loop.stop()


def test_a_callback_never_runs_inside_a_tick():
    inside, overlaps = threading.Event(), []

    def tick() -> None:
        inside.set()
        time.sleep(0.0005)      # a tick that takes a while, so a callback would overlap it if it could
        inside.clear()
    loop = TickThread(0.001, tick, on_error=pytest.fail)
    loop.start()
    for _ in range(300):
        with loop.lock.callback():
            overlaps.append(inside.is_set())
    loop.stop()
    assert not any(overlaps)


def test_a_flood_of_callbacks_does_not_starve_the_tick():
    ticks, stop = [], threading.Event()
    loop = TickThread(0.001, lambda: ticks.append(1), on_error=pytest.fail)

    def flood() -> None:        # an executor draining queued commands back to back
        while not stop.is_set():
            with loop.lock.callback():
                time.sleep(0.0002)
    flooder = threading.Thread(target=flood, daemon=True)
    flooder.start()
    loop.start()
    try:
        wait_until(lambda: len(ticks) >= 100, timeout_s=10.0, what="100 ticks during the flood")
    finally:
        loop.stop()
        stop.set()
        flooder.join(5)


def test_the_period_can_change_while_running():
    ticks: list[float] = []
    loop = TickThread(0.5, lambda: ticks.append(time.monotonic()), on_error=pytest.fail)
    loop.start()
    wait_until(lambda: len(ticks) >= 1, what="the first tick")
    loop.set_period(0.001)
    wait_until(lambda: len(ticks) >= 50, timeout_s=10.0, what="ticks at the new period")
    loop.stop()


def test_the_loop_gets_the_gil_within_half_a_millisecond():
    # With Python's default 5 ms switch interval, the executor thread's Python work delays a 1 kHz tick 5 periods.
    import sys
    before = sys.getswitchinterval()
    try:
        sys.setswitchinterval(0.005)
        loop = TickThread(0.001, lambda: None, on_error=pytest.fail)
        loop.start()
        loop.stop()
        assert sys.getswitchinterval() <= TickThread.SWITCH_INTERVAL_S == 0.0005
    finally:
        sys.setswitchinterval(before)


def test_a_callback_can_let_ticks_run_while_it_does_io():
    inside, ticks = threading.Event(), []

    def tick() -> None:
        inside.set()
        ticks.append(1)
        inside.clear()
    loop = TickThread(0.001, tick, on_error=pytest.fail)
    loop.start()
    try:
        with loop.lock.callback():
            held = len(ticks)
            with loop.lock.released():     # e.g. a /diagnostics publish
                wait_until(lambda: len(ticks) >= held + 5, what="ticks while the callback is released")
            assert not inside.is_set()    # the lock is the callback's again: no tick is running
            assert loop.lock._lock.acquire(blocking=False)   # held by this thread (re-entrant), not by the loop
            loop.lock._lock.release()
    finally:
        loop.stop()


def test_released_outside_a_callback_is_an_error():
    loop = TickThread(0.001, lambda: None)
    with pytest.raises(RuntimeError):
        with loop.lock.released():
            pass


def test_the_loop_thread_stays_on_the_cpu_it_is_given_and_nowhere_else():
    cpu = max(os.sched_getaffinity(0))
    seen: list[set[int]] = []
    loop = TickThread(0.001, lambda: seen.append(os.sched_getaffinity(0)), on_error=pytest.fail, cpu=cpu)
    loop.start()
    wait_until(lambda: len(seen) >= 3, what="3 ticks")
    loop.stop()
    assert seen[0] == {cpu} and all(s == {cpu} for s in seen)
    assert os.sched_getaffinity(0) != {cpu} or len(os.sched_getaffinity(0)) == 1   # only the loop's thread


def test_any_cpu_leaves_the_affinity_alone_and_a_cpu_not_allowed_is_refused_naming_the_allowed():
    allowed = os.sched_getaffinity(0)
    seen: list[set[int]] = []
    loop = TickThread(0.001, lambda: seen.append(os.sched_getaffinity(0)), on_error=pytest.fail)
    loop.start()
    wait_until(lambda: seen, what="a tick")
    loop.stop()
    assert seen[0] == allowed
    with pytest.raises(CpgConfigError, match=r"cpu_affinity = 4096 is not allowed: expected -1 \(any CPU\) or one "
                                             r"of this process's CPUs \["):
        TickThread(0.001, lambda: None, cpu=4096)
    with pytest.raises(CpgConfigError, match="cpu_affinity = True"):
        TickThread(0.001, lambda: None, cpu=True)


_FIFO_PERMITTED = subprocess.run([sys.executable, "-c", "import os; os.sched_setscheduler(0, os.SCHED_FIFO, "
                                  "os.sched_param(1))"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _FIFO_PERMITTED, reason="this machine grants no SCHED_FIFO (root, CAP_SYS_NICE or rtprio)")
def test_the_loop_thread_runs_at_its_own_priority_and_the_caller_keeps_its_scheduling():
    seen: list[tuple[int, int]] = []
    loop = TickThread(0.001, lambda: seen.append((os.sched_getscheduler(0), os.sched_getparam(0).sched_priority)),
                      on_error=pytest.fail)
    loop.realtime_priority = 7
    loop.start()
    wait_until(lambda: len(seen) >= 3, what="3 ticks")
    loop.stop()
    assert set(seen) == {(os.SCHED_FIFO, 7)}
    assert os.sched_getscheduler(0) == os.SCHED_OTHER   # only the loop's thread
