"""Defaults of the bridge's nodes, read from their YAML files (installed in share/aibo_bridge/config)."""
from __future__ import annotations

from pathlib import Path

from cpg_core.config import find_config, load_node_parameters


def config_path(name: str) -> Path:
    """share/aibo_bridge/config/<name> when installed (ament index), else the workspace config folder."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
        try:
            candidate = Path(get_package_share_directory("aibo_bridge")) / "config" / name
            if candidate.is_file():
                return candidate
        except PackageNotFoundError:
            pass
    except ImportError:
        pass
    return find_config(name)


def node_defaults(node_name: str, file_name: str) -> dict:
    """The ``/**:`` (or ``<node>:``) ``ros__parameters:`` mapping of a ROS parameter file."""
    return load_node_parameters(config_path(file_name), node_name)
