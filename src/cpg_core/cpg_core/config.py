"""Find and read the workspace's YAML configuration (robot profiles, gait tables, mappings, node parameters).

Search order for a bare file name:
1. the directory in the environment variable CPG_CONFIG_DIR, if set;
2. the installed share folder, ``<prefix>/share/cpg_core/config`` (colcon install tree);
3. each ``<prefix>/share/cpg_core/config`` on AMENT_PREFIX_PATH;
4. the source tree's ``config/`` (running from a checkout without installing).
A path containing a separator, or an existing file, is used as given.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from .errors import CpgConfigError


def config_dirs() -> list[Path]:
    """The directories searched for config files, in order."""
    dirs: list[Path] = []
    if os.environ.get("CPG_CONFIG_DIR"):
        dirs.append(Path(os.environ["CPG_CONFIG_DIR"]))
    here = Path(__file__).resolve().parent
    # Installed: <prefix>/lib/pythonX.Y/site-packages/cpg_core/config.py -> <prefix>/share/cpg_core/config
    dirs.append(here.parents[3] / "share" / "cpg_core" / "config" if len(here.parents) > 3 else here)
    for prefix in filter(None, os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)):
        dirs.append(Path(prefix) / "share" / "cpg_core" / "config")
    # Source checkout: <repo>/src/cpg_core/cpg_core/config.py -> <repo>/config
    dirs.append(here.parents[2] / "config" if len(here.parents) > 2 else here)
    seen, unique = set(), []
    for d in dirs:
        if d not in seen:
            seen.add(d)
            unique.append(d)
    return unique


def find_config(name: str | os.PathLike) -> Path:
    """Resolve a config file name (``'gaits.yaml'``) or path to an existing file."""
    path = Path(name)
    if path.is_file():
        return path
    if os.sep not in str(name):
        for directory in config_dirs():
            candidate = directory / path
            if candidate.is_file():
                return candidate
    searched = ", ".join(str(d) for d in config_dirs())
    raise CpgConfigError("config file", str(name), f"an existing file, or a file name found in: {searched}")


def load_yaml(name: str | os.PathLike) -> dict[str, Any]:
    """Read a YAML config file (see `find_config`) into a dict."""
    path = find_config(name)
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except yaml.YAMLError as exc:
        raise CpgConfigError("config file", str(path), f"valid YAML ({exc})") from exc
    if not isinstance(data, dict):
        raise CpgConfigError("config file", str(path), "a YAML mapping at the top level")
    return data


def load_node_parameters(name: str | os.PathLike, node_name: str) -> dict[str, Any]:
    """The ``ros__parameters`` mapping of ``node_name`` in a ROS 2 params file (see `load_yaml`).

    The node's own section (``node_name`` or ``/node_name``) is used if present, else the ``/**`` wildcard;
    the nodes read their defaults this way, so a params file and the defaults share one format.
    """
    data = load_yaml(name)
    for key in (node_name, "/" + node_name, "/**"):
        section = data.get(key)
        if isinstance(section, dict) and "ros__parameters" in section:
            params = section["ros__parameters"]
            if not isinstance(params, dict):
                raise CpgConfigError(f"{name}: {key}.ros__parameters", params, "a mapping of parameter names")
            return dict(params)
    raise CpgConfigError(f"{name} sections", sorted(map(str, data)),
                         f"a '/**' or '{node_name}' section with a 'ros__parameters' mapping")
