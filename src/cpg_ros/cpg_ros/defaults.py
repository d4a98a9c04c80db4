"""The node's parameter defaults, read from the one params file config/cpg_node.yaml (no defaults in code)."""
from __future__ import annotations

from typing import Any

from cpg_core import CpgConfigError, load_yaml

PARAMS_FILE = "cpg_node.yaml"


def load_node_defaults(node_name: str = "cpg_node", file_name: str = PARAMS_FILE) -> dict[str, Any]:
    """The ``ros__parameters`` of ``node_name`` (or of the ``/**`` wildcard) in the params file."""
    data = load_yaml(file_name)
    for key in (node_name, "/" + node_name, "/**"):
        section = data.get(key)
        if isinstance(section, dict) and isinstance(section.get("ros__parameters"), dict):
            return dict(section["ros__parameters"])
    raise CpgConfigError(f"{file_name} sections", list(data),
                         f"a '/**' or '{node_name}' section with 'ros__parameters'")
