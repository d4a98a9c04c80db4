"""SIGINT / SIGTERM of every node: a flag, never an exception (no ROS import, so it installs before rclpy).

A KeyboardInterrupt raised from a signal handler lands wherever the interpreter happens to be: inside an rclpy
call (pybind11 turns it into a RuntimeError), half-way through a constructor, inside a thread join of a
bridge's link close. A hardware bridge then skips its motors-off path. So the handler only sets a flag, and
`run_node`'s loop sees it within one spin timeout; rclpy is initialised without signal handlers of its own.
"""
from __future__ import annotations

import signal
import threading
from typing import Any


class StopSignals:
    """Install at the top of a node's module (before the slow imports); `run_node` reads `event`."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.count = 0

    @property
    def requested(self) -> bool:
        return self.event.is_set()

    def install(self) -> None:
        for sig in (signal.SIGINT, signal.SIGTERM):   # also when started with SIGINT ignored (background job)
            signal.signal(sig, self._on_signal)

    def finished(self) -> None:
        """The stop is complete: ignore further signals. Python puts the default action back for its handlers
        while the interpreter finalises, so a late Ctrl-C would otherwise turn a clean exit 0 into -2."""
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)

    def _on_signal(self, signum: int, frame: Any) -> None:
        self.count += 1
        self.event.set()


STOP = StopSignals()   # one per process: a process runs one node
