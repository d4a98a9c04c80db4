"""Node parameters for the benchmarks, read through the loaders the nodes themselves use.

A benchmark that starts a node with `-p name:=value` or reads a default must not spell the parameter names on
its own: ROS ignores an override of a parameter a node does not declare, so after a rename the benchmark would
silently measure the default. `ros_args` refuses a name the node does not declare, naming the ones it does.
"""
from __future__ import annotations

from typing import Any

# Parameters every rclpy node has besides its own.
BUILTIN = ("use_sim_time",)


# Each node's params file (the node modules are not imported: they install their signal handlers on import).
PARAMS_FILES = {"cpg_node": "cpg_node.yaml", "sim_node": "sim_node.yaml", "aibo_node": "aibo_node.yaml"}


def node_defaults(node: str) -> dict[str, Any]:
    """The parameter defaults of cpg_node, sim_node or aibo_node, from the loader the nodes use."""
    from cpg_node_kit.parameters import load_defaults
    if node not in PARAMS_FILES:
        raise KeyError(f"no parameter loader for node {node!r}: allowed {', '.join(PARAMS_FILES)}")
    return load_defaults(PARAMS_FILES[node], node)[0]


def _ros_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)            # keeps the decimal point: 2.0 stays a double
    return str(value)


def ros_args(node: str, **values: Any) -> list[str]:
    """`--ros-args -p name:=value ...` for `node`; KeyError for a name the node does not declare."""
    known = set(node_defaults(node)) | set(BUILTIN)
    unknown = sorted(set(values) - known)
    if unknown:
        raise KeyError(f"{node} has no parameter {', '.join(unknown)}: it declares {', '.join(sorted(known))}")
    args = ["--ros-args"]
    for name, value in values.items():
        args += ["-p", f"{name}:={_ros_value(value)}"]
    return args
