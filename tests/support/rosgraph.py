"""A test-side rclpy node and deadline-based waiting, for tests that talk to nodes in other processes."""
from __future__ import annotations

import time
from typing import Callable, Optional

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node


class Probe:
    """An rclpy node living in the test process; `spin_until` spins it until a condition holds or a deadline."""

    def __init__(self, name: str = "test_probe", namespace: str = "") -> None:
        if not rclpy.ok():
            rclpy.init()
        self.node: Node = rclpy.create_node(name, namespace=namespace)
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)

    def spin_until(self, condition: Callable[[], bool], timeout: float, what: str = "condition") -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
            self.executor.spin_once(timeout_sec=min(remaining, 0.05))

    def publish_until(self, publish: Callable[[], None], condition: Callable[[], bool], timeout: float,
                      what: str = "condition", period: float = 0.02) -> None:
        """Call `publish` every `period` s (like a node streaming commands) while spinning until `condition`."""
        deadline = time.monotonic() + timeout
        while not condition():
            if time.monotonic() > deadline:
                raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
            publish()
            self.spin_for(period)

    def spin_for(self, seconds: float) -> None:
        """Spin for a fixed *measurement window* (collecting data), not as synchronisation."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.05, max(0.0, end - time.monotonic())))

    def call(self, client, request, timeout: float = 10.0, resend_after: Optional[float] = None):
        """Call a service once the server is up; return the response. ``resend_after`` (for requests that only
        read): send the request again if no reply came within that many seconds, since a reply the server sends
        before its reply writer has matched this client is lost (the DDS discovery race of ROS 2 services)."""
        deadline = time.monotonic() + timeout
        while not client.wait_for_service(timeout_sec=0.1):
            if time.monotonic() > deadline:
                raise TimeoutError(f"service {client.srv_name} not available within {timeout} s")
        while True:
            future = client.call_async(request)
            remaining = deadline - time.monotonic()
            last = resend_after is None or remaining <= resend_after
            try:
                self.spin_until(future.done, max(0.1, remaining) if last else resend_after,
                                f"reply from {client.srv_name}")
                return future.result()
            except TimeoutError:
                if last:
                    raise
                client.remove_pending_request(future)

    def close(self) -> None:
        self.executor.remove_node(self.node)
        self.node.destroy_node()


def shutdown() -> None:
    rclpy.try_shutdown()
