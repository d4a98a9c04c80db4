"""SIGINT / SIGTERM handling of the hardware bridge: a flag, never an exception (no ROS import)."""
from __future__ import annotations

import signal
import threading


class StopSignals:
    """SIGINT / SIGTERM only set a flag; main's loop sees it within one spin timeout.

    A hardware bridge must get to the link's close (motors off) whatever the signal timing, so nothing here raises: a
    KeyboardInterrupt raised from a handler lands wherever the interpreter is (inside the link thread's join,
    inside an rclpy call, half-way through the constructor) and skips the motors-off path. A second or third
    Ctrl-C during shutdown changes nothing; shutdown is bounded by the link's timeouts (`shutdown_budget_s`).
    """

    def __init__(self) -> None:
        self.event = threading.Event()
        self.count = 0

    def install(self) -> None:
        for sig in (signal.SIGINT, signal.SIGTERM):   # also when started with SIGINT ignored (background job)
            signal.signal(sig, self._on_signal)

    def finished(self) -> None:
        """The stop is complete (motors off written): ignore further signals. Python puts the default action
        back for its handlers while the interpreter finalises, so a late Ctrl-C would otherwise end an exit
        that has nothing left to do with -2 instead of 0."""
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)

    def _on_signal(self, signum: int, frame) -> None:
        self.count += 1
        self.event.set()


# Installed when aibo_node is imported, before rclpy is: the imports take a second, and a Ctrl-C in that time
# must be a clean stop too, not a KeyboardInterrupt traceback.
STOP = StopSignals()
