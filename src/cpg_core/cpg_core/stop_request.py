"""Ctrl-C bookkeeping for the nodes' main() functions (no ROS import; cpg_node and sim_node share it).

rclpy's own SIGINT handler shuts the context down (spin then raises ExternalShutdownException at a safe point)
and chains to the handler that was installed before rclpy.init. That handler only remembers the request:
raising KeyboardInterrupt there would land at a random point, inside an rclpy call (pybind11 turns it into a
RuntimeError) or half-way through building an rclpy Task. Before rclpy.init nothing else would stop the
process, so there it does raise KeyboardInterrupt. SIGTERM is left to rclpy (context shutdown).
"""
from __future__ import annotations

import signal
import threading
from typing import Any


class StopRequest:
    """Install before rclpy.init, call `rclpy_ready()` right after it, ask `expected()` about an exception."""

    def __init__(self) -> None:
        self._requested = threading.Event()
        self._rclpy_handles_sigint = threading.Event()

    def install(self) -> None:
        signal.signal(signal.SIGINT, self._on_sigint)

    def rclpy_ready(self) -> None:
        self._rclpy_handles_sigint.set()

    @property
    def requested(self) -> bool:
        return self._requested.is_set()

    def expected(self, context_ok: bool) -> bool:
        """True if an exception out of spin is the requested shutdown (Ctrl-C, or the context already shut)."""
        return self.requested or not context_ok

    def finished(self) -> None:
        """main() is done (node destroyed, rclpy shut down): ignore further Ctrl-C / SIGTERM. Python puts the
        default action back for its handlers while the interpreter finalises, so a second signal right after
        the first stop would otherwise turn a clean exit 0 into -2 / -15."""
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)

    def _on_sigint(self, signum: int, frame: Any) -> None:
        self._requested.set()
        if not self._rclpy_handles_sigint.is_set():
            raise KeyboardInterrupt
