"""A node's control loop on a thread of its own, as ros2_control runs its update loop, instead of an executor timer.

rclpy's SingleThreadedExecutor spends about 1 ms of Python per wake-up to find the ready callback (measured on
this project's 2-core machine: a 0.58 ms cpg_node tick cost 1.57 ms per `spin_once`), so a 1 kHz timer can
never be met and the loop runs flat out. Here the tick runs on its own thread, paced by the monotonic clock
(`time.sleep` to the next deadline; a late wake-up skips the lost ticks, never a burst), and the executor only
wakes for commands and sensor messages. Both hold one `TickLock` (`SerializedExecutor` below), so a callback
never runs in the middle of a tick and the node's state needs no other locking; a waiting tick goes before the
next callback, so a flood of commands cannot starve the loop.

Only for wall-clock time: under ``use_sim_time`` a node keeps its executor timer, which follows /clock.
"""
from __future__ import annotations

import sys
import threading
import time
from contextlib import contextmanager
from typing import Callable, Iterator, Optional

from rclpy.executors import ConditionReachedException, ShutdownException, SingleThreadedExecutor, TimeoutException

from .realtime import check_cpu, pin_this_thread, set_thread_fifo_priority


class TickLock:
    """The one lock of a node's tick and its callbacks. A tick that waits for it goes before the next callback
    (a plain lock is not fair: an executor draining a flood of commands would take it back at once)."""

    YIELD_S = 1e-4   # a callback's wait while a tick is waiting for the lock

    def __init__(self) -> None:
        self._lock = threading.RLock()
        self._tick_waiting = threading.Event()

    @contextmanager
    def tick(self) -> Iterator[None]:
        self._tick_waiting.set()
        with self._lock:
            self._tick_waiting.clear()
            yield

    @contextmanager
    def callback(self) -> Iterator[None]:
        self._wait_for_ticks()
        with self._lock:
            yield

    @contextmanager
    def released(self) -> Iterator[None]:
        """Inside a callback: lets ticks run while the callback does I/O that reads none of the node's state
        (a /diagnostics publish: the message is built, serialised and sent with the loop still ticking)."""
        self._lock.release()   # RuntimeError if this thread does not hold it: a callback only
        try:
            yield
        finally:
            self._wait_for_ticks()
            self._lock.acquire()

    def _wait_for_ticks(self) -> None:
        while self._tick_waiting.is_set():
            time.sleep(self.YIELD_S)


class TickThread:
    """Calls ``tick()`` every ``period_s`` seconds holding its `lock`, until `stop`. An exception in a tick ends
    the loop and is passed to ``on_error``. A node that has one as its ``tick_thread`` attribute gets it run by
    `run_node`: callbacks under the same lock, started after the executor exists, stopped before the node is
    destroyed, a failure logged and the process ended with exit code 1."""

    def __init__(self, period_s: float, tick: Callable[[], None],
                 on_error: Optional[Callable[[BaseException], None]] = None, name: str = "tick",
                 cpu: int = -1) -> None:
        self.period_s = float(period_s)
        self.cpu = check_cpu(cpu)   # -1: any; else the loop's thread stays on this CPU (cpg_node_kit.realtime)
        # > 0: the loop's thread on SCHED_FIFO at this priority, set by a node after set_fifo_priority (which puts
        # the process's other threads one below)
        self.realtime_priority = 0
        self.lock = TickLock()
        self.on_error = on_error
        self._tick = tick
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)

    # The executor's Python work holds the GIL for up to the switch interval (default 5 ms) before a waiting
    # tick gets it: 5 periods at 1 kHz. As sim_node and aibo_node do, hand it over within 0.5 ms.
    SWITCH_INTERVAL_S = 0.0005

    def start(self) -> None:
        sys.setswitchinterval(min(sys.getswitchinterval(), self.SWITCH_INTERVAL_S))
        self._thread.start()

    def set_period(self, period_s: float) -> None:
        self.period_s = float(period_s)   # from the next deadline on

    def stop(self, timeout_s: float = 5.0) -> None:
        self._stop.set()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(timeout_s)

    def _run(self) -> None:
        try:
            pin_this_thread(self.cpu)
            set_thread_fifo_priority(self.realtime_priority)
            deadline = time.monotonic()
            while not self._stop.is_set():
                with self.lock.tick():
                    if self._stop.is_set():
                        return
                    self._tick()
                deadline += self.period_s
                now = time.monotonic()
                if deadline < now - self.period_s:   # more than a period behind: skip to now, no burst
                    deadline = now
                if deadline > now:
                    time.sleep(deadline - now)
        except BaseException as exc:   # noqa: BLE001 - reported (run_node: logged, the process ends with 1)
            if self.on_error is not None:
                self.on_error(exc)


class SerializedExecutor(SingleThreadedExecutor):
    """A SingleThreadedExecutor that runs every callback holding ``lock`` (shared with a `TickThread`)."""

    def __init__(self, lock: TickLock) -> None:
        super().__init__()
        self.lock = lock

    def spin_once(self, timeout_sec: Optional[float] = None) -> None:
        try:
            handler, _, _ = self.wait_for_ready_callbacks(timeout_sec)
        except (ShutdownException, TimeoutException, ConditionReachedException):
            return
        with self.lock.callback():
            handler()
        if handler.exception() is not None:
            raise handler.exception()
        handler.result()
