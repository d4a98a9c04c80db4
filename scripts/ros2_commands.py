"""Carry out `ros2 ...` command lines (the subset the README and the demo use) with rclpy, as the real CLI would.

The `ros2` command (ros2cli) is not installable on this machine, but every command the README tells a user to type
must still be proven, and the demo drives the robot with exactly those lines. This module parses such a line and
performs the same ROS operation from an rclpy node:

    ros2 run PKG EXE [ARGS...]                        -> NodeProcess (ament-index look-up, lib/PKG/EXE)
    ros2 topic pub --once TOPIC TYPE 'YAML'           -> publish one message built from YAML (reliable, depth 1),
                                                         after waiting for a matching subscription (as --once does)
    ros2 topic pub -r RATE [-t TIMES] TOPIC TYPE 'YAML' -> a stream at RATE Hz (TIMES messages, else until replaced),
                                                         published from a timer while the caller spins; the next
                                                         pub on the same topic replaces it (a Ctrl-C and a new line)
    ros2 topic echo --once TOPIC [TYPE]               -> wait for one message
    ros2 service call SERVICE TYPE ['YAML']           -> call the service, return the response
    ros2 param set NODE NAME VALUE                    -> SetParameters; VALUE parsed as YAML (so `2` is an integer)
    ros2 param get NODE NAME                          -> GetParameters
"""
from __future__ import annotations

import importlib
import shlex
import time
from dataclasses import dataclass
from typing import Any, Optional

import yaml
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import GetParameters, SetParameters
from rclpy.qos import QoSProfile, ReliabilityPolicy

from rclpy.executors import Executor
from rclpy.node import Node

from graph_processes import NodeProcess


@dataclass
class CliResult:
    ok: bool
    value: Any = None
    text: str = ""


def import_interface(type_name: str):
    """`std_msgs/msg/String` (or `std_msgs/String`) -> the Python class."""
    parts = type_name.split("/")
    if len(parts) == 2:
        pkg, kind, name = parts[0], "msg", parts[1]
    elif len(parts) == 3:
        pkg, kind, name = parts
    else:
        raise ValueError(f"interface type {type_name!r} is not of the form pkg/msg/Name")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


def fill_message(msg: Any, values: Optional[dict]) -> Any:
    """Set fields from a dict the way `ros2 topic pub` does (basic values cast to the field's type)."""
    for key, value in (values or {}).items():
        if not hasattr(msg, key):
            raise ValueError(f"{type(msg).__name__} has no field {key!r}")
        current = getattr(msg, key)
        if hasattr(current, "get_fields_and_field_types") and isinstance(value, dict):
            fill_message(current, value)
        elif isinstance(current, (bool, int, float, str)):
            setattr(msg, key, type(current)(value))
        else:
            setattr(msg, key, value)
    return msg


def parameter_value(value: Any) -> ParameterValue:
    """A YAML-parsed CLI value as the ParameterValue `ros2 param set` sends."""
    pv = ParameterValue()
    if isinstance(value, bool):
        pv.type, pv.bool_value = ParameterType.PARAMETER_BOOL, value
    elif isinstance(value, int):
        pv.type, pv.integer_value = ParameterType.PARAMETER_INTEGER, value
    elif isinstance(value, float):
        pv.type, pv.double_value = ParameterType.PARAMETER_DOUBLE, value
    else:
        pv.type, pv.string_value = ParameterType.PARAMETER_STRING, str(value)
    return pv


def python_value(pv: ParameterValue) -> Any:
    return {
        ParameterType.PARAMETER_BOOL: lambda: pv.bool_value,
        ParameterType.PARAMETER_INTEGER: lambda: pv.integer_value,
        ParameterType.PARAMETER_DOUBLE: lambda: pv.double_value,
        ParameterType.PARAMETER_STRING: lambda: pv.string_value,
    }.get(pv.type, lambda: None)()


PUB_OPTIONS = {"-r": "rate", "--rate": "rate", "-t": "times", "--times": "times"}


def pub_options(args: list[str]) -> tuple[dict[str, str], list[str]]:
    """`ros2 topic pub` options with a value (-r/--rate, -t/--times) and the remaining arguments."""
    options, rest, k = {}, [], 0
    while k < len(args):
        if args[k] in PUB_OPTIONS and k + 1 < len(args):
            options[PUB_OPTIONS[args[k]]] = args[k + 1]
            k += 2
            continue
        rest.append(args[k])
        k += 1
    return options, rest


def _service_name(node: str, suffix: str) -> str:
    return node.rstrip("/") + "/" + suffix


class Ros2Cli:
    """Runs `ros2 ...` command lines against the live graph through one rclpy node and its executor."""

    def __init__(self, node: Node, executor: Executor, timeout: float = 15.0) -> None:
        self.node = node
        self.executor = executor
        self.timeout = timeout
        # One publisher per topic, kept: a fresh writer per command could publish before the subscriber's side
        # has matched it (the same race `ros2 topic pub --once` has), and a kept one is matched after the first.
        self._publishers: dict = {}
        self._streams: dict = {}   # topic -> timer of a `-r RATE` stream

    def spin_until(self, condition, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError(f"timed out after {timeout} s waiting for {what}")
            self.executor.spin_once(timeout_sec=min(remaining, 0.02))

    def call(self, client, request, timeout: float):
        self.spin_until(lambda: client.service_is_ready(), timeout, f"service {client.srv_name}")
        future = client.call_async(request)
        self.spin_until(future.done, timeout, f"reply from {client.srv_name}")
        return future.result()

    def run(self, line: str, env: Optional[dict] = None) -> CliResult | NodeProcess:
        args = shlex.split(line)
        if not args or args[0] != "ros2":
            raise ValueError(f"not a ros2 command: {line!r}")
        verb = args[1:3]
        if args[1] == "run":
            return NodeProcess(args[2], args[3], args[4:], env=env)
        if verb == ["topic", "pub"]:
            return self._pub([a for a in args[3:] if a != "--once"])
        if verb == ["topic", "echo"]:
            return self._echo([a for a in args[3:] if a != "--once"])
        if verb == ["service", "call"]:
            return self._call(args[3:])
        if verb == ["param", "set"]:
            return self._param_set(args[3], args[4], " ".join(args[5:]))
        if verb == ["param", "get"]:
            return self._param_get(args[3], args[4])
        raise ValueError(f"unsupported ros2 command: {line!r}")

    def _pub(self, rest: list[str]) -> CliResult:
        options, rest = pub_options(rest)
        topic, type_name = rest[0], rest[1]
        cls = import_interface(type_name)
        msg = fill_message(cls(), yaml.safe_load(rest[2]) if len(rest) > 2 else None)
        pub = self._publishers.get((topic, cls))
        if pub is None:
            pub = self.node.create_publisher(cls, topic, QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
            self._publishers[(topic, cls)] = pub
        self.spin_until(lambda: pub.get_subscription_count() > 0, self.timeout, f"a subscriber on {topic}")
        old = self._streams.pop(topic, None)
        if old is not None:
            self.node.destroy_timer(old)
        if "rate" in options:
            self._stream(topic, pub, msg, float(options["rate"]), int(options.get("times", 0)))
        pub.publish(msg)
        end = time.monotonic() + 0.05  # a few spins so the reliable write is handed to DDS before we return
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.01)
        return CliResult(True, msg, f"publishing #1: {msg}")

    def _stream(self, topic: str, pub, msg, rate_hz: float, times: int) -> None:
        sent = [1]   # the first message is published right away, as the CLI does

        def tick() -> None:
            if times and sent[0] >= times:
                self.node.destroy_timer(self._streams.pop(topic))
                return
            pub.publish(msg)
            sent[0] += 1
        self._streams[topic] = self.node.create_timer(1.0 / rate_hz, tick)

    def _echo(self, rest: list[str]) -> CliResult:
        topic = rest[0]
        if len(rest) > 1:
            cls = import_interface(rest[1])
        else:
            self.spin_until(lambda: any(n == topic for n, _ in self.node.get_topic_names_and_types()),
                                  self.timeout, f"topic {topic} to appear")
            types = dict(self.node.get_topic_names_and_types())[topic]
            cls = import_interface(types[0])
        got: list = []
        sub = self.node.create_subscription(cls, topic, got.append, 10)
        try:
            self.spin_until(lambda: bool(got), self.timeout, f"a message on {topic}")
        finally:
            self.node.destroy_subscription(sub)
        return CliResult(True, got[0], str(got[0]))

    def _call(self, rest: list[str]) -> CliResult:
        service, type_name = rest[0], rest[1]
        cls = import_interface(type_name if "/srv/" in type_name else type_name.replace("/", "/srv/", 1))
        request = fill_message(cls.Request(), yaml.safe_load(rest[2]) if len(rest) > 2 else None)
        client = self.node.create_client(cls, service)
        try:
            response = self.call(client, request, self.timeout)
        finally:
            self.node.destroy_client(client)
        ok = bool(getattr(response, "success", True))
        return CliResult(ok, response, str(response))

    def _param_set(self, node: str, name: str, value_text: str) -> CliResult:
        client = self.node.create_client(SetParameters, _service_name(node, "set_parameters"))
        try:
            req = SetParameters.Request(parameters=[Parameter(name=name, value=parameter_value(yaml.safe_load(value_text)))])
            result = self.call(client, req, self.timeout).results[0]
        finally:
            self.node.destroy_client(client)
        text = "Set parameter successful" if result.successful else f"Setting parameter failed: {result.reason}"
        return CliResult(result.successful, result.reason, text)

    def _param_get(self, node: str, name: str) -> CliResult:
        client = self.node.create_client(GetParameters, _service_name(node, "get_parameters"))
        try:
            values = self.call(client, GetParameters.Request(names=[name]), self.timeout).values
        finally:
            self.node.destroy_client(client)
        value = python_value(values[0]) if values else None
        return CliResult(value is not None, value, f"Parameter value is: {value}")

    def close(self) -> None:
        for timer in self._streams.values():
            self.node.destroy_timer(timer)
        self._streams.clear()
        for pub in self._publishers.values():
            self.node.destroy_publisher(pub)
        self._publishers.clear()

