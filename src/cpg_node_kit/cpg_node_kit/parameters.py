"""Parameters of a node, declared from its YAML defaults with the YAML's own comments as descriptions.

One rule on every node: a parameter's type is its default's; an integer is accepted (and stored as a double)
where the default is a float (`-p frequency_hz:=2`, `ros2 param set ... rate_hz 100`); only the names in
`runtime` can change after start-up; setting a name the node does not have returns a reason naming it.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable, Mapping

from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.exceptions import ParameterNotDeclaredException
from rclpy.node import Node
from rclpy.parameter import Parameter

from cpg_core.config import find_config, load_node_parameters
from cpg_core.errors import CpgConfigError, undeclared_parameter_reason

from .yaml_descriptions import parameter_descriptions


def typed(name: str, value: Any, default: Any) -> Any:
    """`value` as the type of `default` (int -> float allowed; None default: anything), or CpgConfigError."""
    if default is None or value is None:
        return value
    if isinstance(default, float):
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
        raise CpgConfigError(name, value, "a number")
    if isinstance(default, (list, tuple)):
        if isinstance(value, (list, tuple)):
            return list(value)
        raise CpgConfigError(name, value, "a list")
    if type(value) is not type(default):
        raise CpgConfigError(name, value, f"a {type(default).__name__}")
    return value


def load_defaults(file_name: str, node_name: str) -> tuple[dict[str, Any], dict[str, str]]:
    """(defaults, descriptions) of `node_name` from the params file `file_name` (cpg_core.config lookup)."""
    path = find_config(file_name)
    return load_node_parameters(path, node_name), parameter_descriptions(path)


def declare_parameters(node: Node, file_name: str, *, runtime: Iterable[str] = (),
                       extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Declare every parameter of the node's params file; return {name: value in force, typed as its default}.

    `extra` are parameters with no YAML default (value None = unset, e.g. cpg_node's frequency_hz: the
    mapping's frequency), described in the file's comments like the others.
    """
    defaults, descriptions = load_defaults(file_name, node.get_name())
    defaults = {**defaults, **(extra or {})}
    runtime = tuple(runtime)
    source = Path(file_name).name
    _doubles_for_integers(node, defaults)
    values: dict[str, Any] = {}
    for name, default in defaults.items():
        text = descriptions.get(name) or f"see config/{source}"
        # dynamic typing: rclpy would refuse an int for a double parameter; `typed` checks the type instead
        declared = node.declare_parameter(name, default, ParameterDescriptor(
            dynamic_typing=True, read_only=name not in runtime, description=f"{text} (default {default!r})"))
        values[name] = typed(name, declared.value, default)
    floats = {n for n, d in defaults.items() if isinstance(d, float)}
    node.add_pre_set_parameters_callback(lambda ps: [_as_double(p) if p.name in floats else p for p in ps])
    _name_undeclared(node, list(runtime) if runtime else None)
    return values


def _doubles_for_integers(node: Node, defaults: Mapping[str, Any]) -> None:
    """`-p rate_hz:=100` stores a double, so `ros2 param get` shows one where one is meant, read-only or not.

    rclpy has no public hook between parsing the command line and declaring: the overrides are converted in
    its table before the parameters are declared."""
    overrides = getattr(node, "_parameter_overrides", {})
    for name, default in defaults.items():
        given = overrides.get(name)
        if isinstance(default, float) and given is not None and given.type_ == Parameter.Type.INTEGER:
            overrides[name] = Parameter(name, Parameter.Type.DOUBLE, float(given.value))


def _as_double(p: Parameter) -> Parameter:
    return Parameter(p.name, Parameter.Type.DOUBLE, float(p.value)) if p.type_ == Parameter.Type.INTEGER else p


def _name_undeclared(node: Node, settable: list[str] | None) -> None:
    """rclpy's parameter service answers an undeclared name with a reason that names none: name it."""
    original = node.set_parameters_atomically
    suffix = " (the settable ones)" if settable else " (all read-only)"

    def set_parameters_atomically(parameter_list: list[Parameter]) -> SetParametersResult:
        try:
            return original(parameter_list)
        except ParameterNotDeclaredException:
            return SetParametersResult(successful=False, reason=undeclared_parameter_reason(
                parameter_list, node.list_parameters([], 0).names, settable) + suffix)

    setattr(node, "set_parameters_atomically", set_parameters_atomically)   # the service looks it up on the node
