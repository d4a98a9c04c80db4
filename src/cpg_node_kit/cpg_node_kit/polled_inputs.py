"""Sensor topics a node's control loop reads itself at the start of each tick, instead of an executor callback
per message (as ros2_control's controllers read their state interfaces in the update loop).

rclpy's SingleThreadedExecutor spends about 1 ms of Python per wake-up to find the ready callback, holding the
GIL the tick needs. sim_node publishes imu and foot_contacts at 200 Hz and cpg_node reads imu twice (heading and
sensory feedback): 600 wake-ups a second, measured as a quarter of a CPU in cpg_node's executor thread during
the soak (benchmarks/bench_soak.py), while the tick waited for the GIL. Here each topic has one subscription that
no executor waits on; `poll` takes its messages until none is left (rcl_take) and gives each, in arrival order,
to every handler of that topic, on the calling (tick) thread. A handler never runs beside a tick, as callbacks
under the tick lock did not.

The subscription is rclpy's own (the C extension's Subscription, as Node.create_subscription makes it): remapping
and the node's namespace apply, `ros2 topic info` lists it, and `destroy` ends it (the node's destroy_node does
not know it: call `destroy` first).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.type_support import check_is_valid_msg_type

Handler = Callable[..., None]


class PolledInputs:
    """The polled sensor subscriptions of one node."""

    def __init__(self, node: Node) -> None:
        self._node = node
        self._topics: dict[str, _Topic] = {}
        self.taken = 0   # messages taken so far

    def subscribe(self, msg_type: type, topic: str, handler: Handler, qos: QoSProfile, *, raw: bool = False,
                  with_info: bool = False) -> None:
        """`handler(msg)` for each message on `topic` (`raw`: the serialized bytes; `with_info`:
        ``handler(msg, info)`` with rmw's message info, e.g. ``source_timestamp``); a topic already subscribed
        alike shares its subscription, so every handler sees every message."""
        kind = (msg_type, qos, raw, with_info)
        if topic in self._topics:
            known = self._topics[topic]
            if known.kind != kind:
                raise ValueError(f"{topic!r} is polled as {_describe(known.kind)}; asked for {_describe(kind)}")
            known.handlers.append(handler)
            return
        check_is_valid_msg_type(msg_type)   # imports the message's type support
        with self._node.handle:
            sub = _rclpy.Subscription(self._node.handle, msg_type, topic, qos.get_c_qos_profile())
        self._topics[topic] = _Topic(sub, kind, [handler])

    def poll(self) -> int:
        """Every message waiting on every topic to its handlers; returns how many were taken."""
        count = 0
        for t in self._topics.values():
            msg_type, _qos, raw, with_info = t.kind
            while True:
                with t.sub:
                    taken = t.sub.take_message(msg_type, raw)
                if taken is None:
                    break
                count += 1
                for handler in t.handlers:
                    handler(*taken) if with_info else handler(taken[0])
        self.taken += count
        return count

    def topic_names(self) -> list[str]:
        """The fully qualified names (namespace and remapping applied)."""
        return [t.sub.get_topic_name() for t in self._topics.values()]

    def destroy(self) -> None:
        for t in self._topics.values():
            t.sub.destroy_when_not_in_use()
        self._topics.clear()


@dataclass
class _Topic:
    sub: Any                                 # the C extension's Subscription
    kind: tuple[type, QoSProfile, bool, bool]  # message type, QoS, raw, with_info
    handlers: list[Handler]


def _describe(kind: tuple[type, QoSProfile, bool, bool]) -> str:
    msg_type, qos, raw, with_info = kind
    return (f"{msg_type.__name__} with {qos}{', raw' if raw else ''}{', with message info' if with_info else ''}")
