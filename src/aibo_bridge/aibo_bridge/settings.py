"""Defaults of the bridge's nodes, read from their YAML files (installed in share/aibo_bridge/config)."""
from __future__ import annotations

from pathlib import Path

import yaml

from cpg_core.config import find_config
from cpg_core.errors import CpgConfigError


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
    path = config_path(file_name)
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f) or {}
    section = data.get("/**", data.get(node_name)) if isinstance(data, dict) else None
    params = section.get("ros__parameters") if isinstance(section, dict) else None
    if params is None:
        raise CpgConfigError("parameter file", str(path), f"a mapping '/**: ros__parameters: {{...}}'")
    if not isinstance(params, dict):
        raise CpgConfigError(f"{path}: {node_name}.ros__parameters", params, "a mapping of parameter names")
    return params
